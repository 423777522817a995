#pragma once

// One handler per RPC (one .cc each): validate, convert, call the store / session
// layer, convert back. The services (service/) only check auth and dispatch here.

#include <grpcpp/grpcpp.h>

#include "psoloc/v1/map_service.pb.h"
#include "psoloc/v1/session_service.pb.h"
#include "server/service/service_context.h"

namespace psoloc {

using LocalizeStreamReactor = grpc::ServerBidiReactor<v1::LocalizeRequest, v1::PoseEstimate>;

grpc::ServerUnaryReactor* handle_put_map(ServiceContext& ctx, grpc::CallbackServerContext* call,
                                         const v1::PutMapRequest* request,
                                         v1::PutMapResponse* response);
grpc::ServerUnaryReactor* handle_get_map(ServiceContext& ctx, grpc::CallbackServerContext* call,
                                         const v1::GetMapRequest* request,
                                         v1::GetMapResponse* response);
grpc::ServerUnaryReactor* handle_list_maps(ServiceContext& ctx, grpc::CallbackServerContext* call,
                                           const v1::ListMapsRequest* request,
                                           v1::ListMapsResponse* response);
grpc::ServerUnaryReactor* handle_delete_map(ServiceContext& ctx, grpc::CallbackServerContext* call,
                                            const v1::DeleteMapRequest* request,
                                            v1::DeleteMapResponse* response);

grpc::ServerUnaryReactor* handle_create_session(ServiceContext& ctx,
                                                grpc::CallbackServerContext* call,
                                                const v1::CreateSessionRequest* request,
                                                v1::CreateSessionResponse* response);
grpc::ServerUnaryReactor* handle_get_session(ServiceContext& ctx, grpc::CallbackServerContext* call,
                                             const v1::GetSessionRequest* request,
                                             v1::GetSessionResponse* response);
grpc::ServerUnaryReactor* handle_list_sessions(ServiceContext& ctx,
                                               grpc::CallbackServerContext* call,
                                               const v1::ListSessionsRequest* request,
                                               v1::ListSessionsResponse* response);
grpc::ServerUnaryReactor* handle_close_session(ServiceContext& ctx,
                                               grpc::CallbackServerContext* call,
                                               const v1::CloseSessionRequest* request,
                                               v1::CloseSessionResponse* response);
grpc::ServerUnaryReactor* handle_localize_once(ServiceContext& ctx,
                                               grpc::CallbackServerContext* call,
                                               const v1::LocalizeOnceRequest* request,
                                               v1::LocalizeOnceResponse* response);
grpc::ServerUnaryReactor* handle_put_map_file(ServiceContext& ctx,
                                              grpc::CallbackServerContext* call,
                                              const v1::PutMapFileRequest* request,
                                              v1::PutMapFileResponse* response);
grpc::ServerUnaryReactor* handle_set_pose_hint(ServiceContext& ctx,
                                               grpc::CallbackServerContext* call,
                                               const v1::SetPoseHintRequest* request,
                                               v1::SetPoseHintResponse* response);
grpc::ServerUnaryReactor* handle_relocalize(ServiceContext& ctx, grpc::CallbackServerContext* call,
                                            const v1::RelocalizeRequest* request,
                                            v1::RelocalizeResponse* response);
// The Localize stream's reactor (localize_reactor.cc).
LocalizeStreamReactor* handle_localize(ServiceContext& ctx, grpc::CallbackServerContext* call);
// A stream refused before it starts (e.g. UNAUTHENTICATED).
LocalizeStreamReactor* reject_stream(const grpc::Status& status);

}  // namespace psoloc
