#include <spdlog/spdlog.h>

#include "server/handlers/handlers.h"
#include "server/handlers/limits.h"
#include "server/handlers/unary.h"
#include "server/storage/map_name.h"
#include "wire/map_convert.h"

namespace psoloc {

grpc::ServerUnaryReactor* handle_put_map(ServiceContext& ctx, grpc::CallbackServerContext* call,
                                         const v1::PutMapRequest* request,
                                         v1::PutMapResponse* response) {
  return run_unary(ctx.pool, call, [&ctx, request, response]() -> grpc::Status {
    const v1::Map& map = request->map();
    if (Status s = validate_map_name(map.name()); !s.ok()) return invalid_argument(s.error());
    if (grpc::Status s = check_map_limits(map, ctx.limits); !s.ok()) return s;
    if (Result<Map> core_map = from_proto(map); !core_map.ok()) {
      return invalid_argument(core_map.error());
    }
    Result<bool> replaced = ctx.maps.put(map);
    if (!replaced.ok()) {
      spdlog::error("map={} event=put_failed error=\"{}\"", map.name(), replaced.error());
      return {grpc::StatusCode::INTERNAL, replaced.error()};
    }
    if (*replaced) ctx.prepared_maps.purge();  // the old copy's, once nobody holds it
    *response->mutable_info() = map_info(map);
    response->set_replaced(*replaced);
    spdlog::info("map={} event=put kind={} bytes={} replaced={}", map.name(),
                 response->info().kind(), response->info().size_bytes(), *replaced);
    return grpc::Status::OK;
  });
}

}  // namespace psoloc
