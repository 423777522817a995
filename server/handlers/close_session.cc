#include "server/handlers/handlers.h"
#include "server/handlers/session_convert.h"
#include "server/handlers/unary.h"
#include "server/session/session_id.h"

namespace psoloc {

grpc::ServerUnaryReactor* handle_close_session(ServiceContext& ctx,
                                               grpc::CallbackServerContext* call,
                                               const v1::CloseSessionRequest* request,
                                               v1::CloseSessionResponse* response) {
  const std::string& id = request->id();
  if (Status s = validate_session_id(id); !s.ok()) {
    return finish_now(call, invalid_argument(s.error()));
  }
  // An attached stream ends with ABORTED: the robot must not take it for a normal end.
  std::shared_ptr<Session> session = ctx.sessions.close(
      id, grpc::Status(grpc::StatusCode::ABORTED, "session " + id + " was closed by CloseSession"));
  if (session == nullptr)
    return finish_now(call, {grpc::StatusCode::NOT_FOUND, "no session " + id});
  *response->mutable_session() = to_proto(session->info());
  return finish_now(call, grpc::Status::OK);
}

}  // namespace psoloc
