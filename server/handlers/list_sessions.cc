#include "server/handlers/handlers.h"
#include "server/handlers/session_convert.h"
#include "server/handlers/unary.h"

namespace psoloc {

grpc::ServerUnaryReactor* handle_list_sessions(ServiceContext& ctx,
                                               grpc::CallbackServerContext* call,
                                               const v1::ListSessionsRequest* /*request*/,
                                               v1::ListSessionsResponse* response) {
  for (const std::shared_ptr<Session>& session : ctx.sessions.list()) {
    *response->add_sessions() = to_proto(session->info());
  }
  return finish_now(call, grpc::Status::OK);
}

}  // namespace psoloc
