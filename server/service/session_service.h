#pragma once

// SessionService: checks the bearer token, then dispatches each RPC to its handler.
// Localize: one stream per session at a time; a second concurrent attach gets
// FAILED_PRECONDITION (see handlers/localize_reactor.cc).

#include "psoloc/v1/session_service.grpc.pb.h"
#include "server/service/service_context.h"

namespace psoloc {

class SessionServiceImpl final : public v1::SessionService::CallbackService {
 public:
  explicit SessionServiceImpl(ServiceContext& ctx) : ctx_(ctx) {}
  // The generated base also declares the synchronous overloads (final, never called).
  using v1::SessionService::CallbackService::CloseSession;
  using v1::SessionService::CallbackService::CreateSession;
  using v1::SessionService::CallbackService::GetSession;
  using v1::SessionService::CallbackService::ListSessions;
  using v1::SessionService::CallbackService::Localize;
  using v1::SessionService::CallbackService::LocalizeOnce;
  using v1::SessionService::CallbackService::Relocalize;
  using v1::SessionService::CallbackService::SetPoseHint;

  grpc::ServerUnaryReactor* CreateSession(grpc::CallbackServerContext* call,
                                          const v1::CreateSessionRequest* request,
                                          v1::CreateSessionResponse* response) override;
  grpc::ServerUnaryReactor* GetSession(grpc::CallbackServerContext* call,
                                       const v1::GetSessionRequest* request,
                                       v1::GetSessionResponse* response) override;
  grpc::ServerUnaryReactor* ListSessions(grpc::CallbackServerContext* call,
                                         const v1::ListSessionsRequest* request,
                                         v1::ListSessionsResponse* response) override;
  grpc::ServerUnaryReactor* CloseSession(grpc::CallbackServerContext* call,
                                         const v1::CloseSessionRequest* request,
                                         v1::CloseSessionResponse* response) override;
  grpc::ServerBidiReactor<v1::LocalizeRequest, v1::PoseEstimate>* Localize(
      grpc::CallbackServerContext* call) override;
  grpc::ServerUnaryReactor* LocalizeOnce(grpc::CallbackServerContext* call,
                                         const v1::LocalizeOnceRequest* request,
                                         v1::LocalizeOnceResponse* response) override;

  grpc::ServerUnaryReactor* SetPoseHint(grpc::CallbackServerContext* call,
                                        const v1::SetPoseHintRequest* request,
                                        v1::SetPoseHintResponse* response) override;
  grpc::ServerUnaryReactor* Relocalize(grpc::CallbackServerContext* call,
                                       const v1::RelocalizeRequest* request,
                                       v1::RelocalizeResponse* response) override;

 private:
  ServiceContext& ctx_;
};

}  // namespace psoloc
