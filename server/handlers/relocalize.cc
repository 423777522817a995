#include "server/handlers/handlers.h"
#include "server/handlers/unary.h"
#include "server/session/session_id.h"

namespace psoloc {

grpc::ServerUnaryReactor* handle_relocalize(ServiceContext& ctx, grpc::CallbackServerContext* call,
                                            const v1::RelocalizeRequest* request,
                                            v1::RelocalizeResponse* /*response*/) {
  if (Status s = validate_session_id(request->session_id()); !s.ok()) {
    return finish_now(call, invalid_argument("session_id: " + s.error()));
  }
  std::shared_ptr<Session> session = ctx.sessions.get(request->session_id());
  if (session == nullptr) {
    return finish_now(call, {grpc::StatusCode::NOT_FOUND, "no session " + request->session_id()});
  }
  grpc::ServerUnaryReactor* reactor = call->DefaultReactor();
  session->change_localizer(
      [](Localizer& localizer) {
        localizer.reset();  // the next scan starts a whole-map search
        return Status::Ok();
      },
      [reactor](const grpc::Status& status) { reactor->Finish(status); });
  return reactor;
}

}  // namespace psoloc
