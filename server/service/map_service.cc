#include "server/service/map_service.h"

#include "server/handlers/handlers.h"
#include "server/handlers/unary.h"

namespace psoloc {

#define PSOLOC_REQUIRE_AUTH(call)                                       \
  do {                                                                  \
    if (grpc::Status denied = ctx_.auth.check(*(call)); !denied.ok()) { \
      return finish_now((call), denied);                                \
    }                                                                   \
  } while (0)

grpc::ServerUnaryReactor* MapServiceImpl::PutMap(grpc::CallbackServerContext* call,
                                                 const v1::PutMapRequest* request,
                                                 v1::PutMapResponse* response) {
  PSOLOC_REQUIRE_AUTH(call);
  return handle_put_map(ctx_, call, request, response);
}

grpc::ServerUnaryReactor* MapServiceImpl::PutMapFile(grpc::CallbackServerContext* call,
                                                     const v1::PutMapFileRequest* request,
                                                     v1::PutMapFileResponse* response) {
  PSOLOC_REQUIRE_AUTH(call);
  return handle_put_map_file(ctx_, call, request, response);
}

grpc::ServerUnaryReactor* MapServiceImpl::GetMap(grpc::CallbackServerContext* call,
                                                 const v1::GetMapRequest* request,
                                                 v1::GetMapResponse* response) {
  PSOLOC_REQUIRE_AUTH(call);
  return handle_get_map(ctx_, call, request, response);
}

grpc::ServerUnaryReactor* MapServiceImpl::ListMaps(grpc::CallbackServerContext* call,
                                                   const v1::ListMapsRequest* request,
                                                   v1::ListMapsResponse* response) {
  PSOLOC_REQUIRE_AUTH(call);
  return handle_list_maps(ctx_, call, request, response);
}

grpc::ServerUnaryReactor* MapServiceImpl::DeleteMap(grpc::CallbackServerContext* call,
                                                    const v1::DeleteMapRequest* request,
                                                    v1::DeleteMapResponse* response) {
  PSOLOC_REQUIRE_AUTH(call);
  return handle_delete_map(ctx_, call, request, response);
}

}  // namespace psoloc
