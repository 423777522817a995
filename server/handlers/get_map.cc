#include "server/handlers/handlers.h"
#include "server/handlers/unary.h"
#include "server/storage/map_name.h"

namespace psoloc {

grpc::ServerUnaryReactor* handle_get_map(ServiceContext& ctx, grpc::CallbackServerContext* call,
                                         const v1::GetMapRequest* request,
                                         v1::GetMapResponse* response) {
  return run_unary(ctx.pool, call, [&ctx, request, response]() -> grpc::Status {
    if (Status s = validate_map_name(request->name()); !s.ok()) return invalid_argument(s.error());
    std::shared_ptr<const v1::Map> map = ctx.maps.get(request->name());
    if (map == nullptr) {
      return {grpc::StatusCode::NOT_FOUND, "no map named '" + request->name() + "'"};
    }
    *response->mutable_map() = *map;
    return grpc::Status::OK;
  });
}

}  // namespace psoloc
