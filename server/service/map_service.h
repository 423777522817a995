#pragma once

// MapService: checks the bearer token, then dispatches each RPC to its handler.

#include "psoloc/v1/map_service.grpc.pb.h"
#include "server/service/service_context.h"

namespace psoloc {

class MapServiceImpl final : public v1::MapService::CallbackService {
 public:
  explicit MapServiceImpl(ServiceContext& ctx) : ctx_(ctx) {}
  // The generated base also declares the synchronous overloads (final, never called).
  using v1::MapService::CallbackService::DeleteMap;
  using v1::MapService::CallbackService::GetMap;
  using v1::MapService::CallbackService::ListMaps;
  using v1::MapService::CallbackService::PutMap;
  using v1::MapService::CallbackService::PutMapFile;

  grpc::ServerUnaryReactor* PutMap(grpc::CallbackServerContext* call,
                                   const v1::PutMapRequest* request,
                                   v1::PutMapResponse* response) override;
  grpc::ServerUnaryReactor* PutMapFile(grpc::CallbackServerContext* call,
                                       const v1::PutMapFileRequest* request,
                                       v1::PutMapFileResponse* response) override;
  grpc::ServerUnaryReactor* GetMap(grpc::CallbackServerContext* call,
                                   const v1::GetMapRequest* request,
                                   v1::GetMapResponse* response) override;
  grpc::ServerUnaryReactor* ListMaps(grpc::CallbackServerContext* call,
                                     const v1::ListMapsRequest* request,
                                     v1::ListMapsResponse* response) override;
  grpc::ServerUnaryReactor* DeleteMap(grpc::CallbackServerContext* call,
                                      const v1::DeleteMapRequest* request,
                                      v1::DeleteMapResponse* response) override;

 private:
  ServiceContext& ctx_;
};

}  // namespace psoloc
