#include "server/handlers/handlers.h"
#include "server/handlers/unary.h"
#include "server/session/session_id.h"
#include "wire/pose_convert.h"

namespace psoloc {

grpc::ServerUnaryReactor* handle_set_pose_hint(ServiceContext& ctx,
                                               grpc::CallbackServerContext* call,
                                               const v1::SetPoseHintRequest* request,
                                               v1::SetPoseHintResponse* /*response*/) {
  if (Status s = validate_session_id(request->session_id()); !s.ok()) {
    return finish_now(call, invalid_argument("session_id: " + s.error()));
  }
  Result<Pose2> pose = from_proto(request->pose(), "pose");
  if (!pose.ok()) return finish_now(call, invalid_argument(pose.error()));
  Result<PoseCovariance> parsed = from_proto(request->covariance(), "covariance");
  if (!parsed.ok()) return finish_now(call, invalid_argument(parsed.error()));
  const PoseCovariance covariance = *parsed;
  std::shared_ptr<Session> session = ctx.sessions.get(request->session_id());
  if (session == nullptr) {
    return finish_now(call, {grpc::StatusCode::NOT_FOUND, "no session " + request->session_id()});
  }
  grpc::ServerUnaryReactor* reactor = call->DefaultReactor();
  const Pose2 hint = *pose;
  session->change_localizer(
      [hint, covariance](Localizer& localizer) {
        return localizer.set_pose_hint(hint, covariance);
      },
      [reactor](const grpc::Status& status) { reactor->Finish(status); });
  return reactor;
}

}  // namespace psoloc
