#include "server/handlers/handlers.h"
#include "server/handlers/session_convert.h"
#include "server/handlers/unary.h"
#include "server/session/session_id.h"

namespace psoloc {

grpc::ServerUnaryReactor* handle_get_session(ServiceContext& ctx, grpc::CallbackServerContext* call,
                                             const v1::GetSessionRequest* request,
                                             v1::GetSessionResponse* response) {
  if (Status s = validate_session_id(request->id()); !s.ok()) {
    return finish_now(call, invalid_argument(s.error()));
  }
  std::shared_ptr<Session> session = ctx.sessions.get(request->id());
  if (session == nullptr) {
    return finish_now(call, {grpc::StatusCode::NOT_FOUND, "no session " + request->id()});
  }
  *response->mutable_session() = to_proto(session->info());  // a snapshot under a short lock
  return finish_now(call, grpc::Status::OK);
}

}  // namespace psoloc
