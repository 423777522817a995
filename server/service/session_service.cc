#include "server/service/session_service.h"

#include "server/handlers/handlers.h"
#include "server/handlers/unary.h"

namespace psoloc {

#define PSOLOC_REQUIRE_AUTH(call)                                       \
  do {                                                                  \
    if (grpc::Status denied = ctx_.auth.check(*(call)); !denied.ok()) { \
      return finish_now((call), denied);                                \
    }                                                                   \
  } while (0)

grpc::ServerUnaryReactor* SessionServiceImpl::CreateSession(grpc::CallbackServerContext* call,
                                                            const v1::CreateSessionRequest* request,
                                                            v1::CreateSessionResponse* response) {
  PSOLOC_REQUIRE_AUTH(call);
  return handle_create_session(ctx_, call, request, response);
}

grpc::ServerUnaryReactor* SessionServiceImpl::GetSession(grpc::CallbackServerContext* call,
                                                         const v1::GetSessionRequest* request,
                                                         v1::GetSessionResponse* response) {
  PSOLOC_REQUIRE_AUTH(call);
  return handle_get_session(ctx_, call, request, response);
}

grpc::ServerUnaryReactor* SessionServiceImpl::ListSessions(grpc::CallbackServerContext* call,
                                                           const v1::ListSessionsRequest* request,
                                                           v1::ListSessionsResponse* response) {
  PSOLOC_REQUIRE_AUTH(call);
  return handle_list_sessions(ctx_, call, request, response);
}

grpc::ServerUnaryReactor* SessionServiceImpl::CloseSession(grpc::CallbackServerContext* call,
                                                           const v1::CloseSessionRequest* request,
                                                           v1::CloseSessionResponse* response) {
  PSOLOC_REQUIRE_AUTH(call);
  return handle_close_session(ctx_, call, request, response);
}

grpc::ServerBidiReactor<v1::LocalizeRequest, v1::PoseEstimate>* SessionServiceImpl::Localize(
    grpc::CallbackServerContext* call) {
  if (grpc::Status denied = ctx_.auth.check(*call); !denied.ok()) return reject_stream(denied);
  return handle_localize(ctx_, call);
}

grpc::ServerUnaryReactor* SessionServiceImpl::LocalizeOnce(grpc::CallbackServerContext* call,
                                                           const v1::LocalizeOnceRequest* request,
                                                           v1::LocalizeOnceResponse* response) {
  PSOLOC_REQUIRE_AUTH(call);
  return handle_localize_once(ctx_, call, request, response);
}

grpc::ServerUnaryReactor* SessionServiceImpl::SetPoseHint(grpc::CallbackServerContext* call,
                                                          const v1::SetPoseHintRequest* request,
                                                          v1::SetPoseHintResponse* response) {
  PSOLOC_REQUIRE_AUTH(call);
  return handle_set_pose_hint(ctx_, call, request, response);
}

grpc::ServerUnaryReactor* SessionServiceImpl::Relocalize(grpc::CallbackServerContext* call,
                                                         const v1::RelocalizeRequest* request,
                                                         v1::RelocalizeResponse* response) {
  PSOLOC_REQUIRE_AUTH(call);
  return handle_relocalize(ctx_, call, request, response);
}

}  // namespace psoloc
