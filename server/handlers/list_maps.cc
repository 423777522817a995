#include "server/handlers/handlers.h"
#include "server/handlers/unary.h"

namespace psoloc {

grpc::ServerUnaryReactor* handle_list_maps(ServiceContext& ctx, grpc::CallbackServerContext* call,
                                           const v1::ListMapsRequest* /*request*/,
                                           v1::ListMapsResponse* response) {
  return run_unary(ctx.pool, call, [&ctx, response]() -> grpc::Status {
    for (v1::MapInfo& info : ctx.maps.list()) *response->add_maps() = std::move(info);
    return grpc::Status::OK;
  });
}

}  // namespace psoloc
