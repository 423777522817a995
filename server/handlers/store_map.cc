#include "server/handlers/store_map.h"

#include <spdlog/spdlog.h>

#include "server/handlers/limits.h"
#include "server/handlers/unary.h"
#include "server/storage/map_name.h"
#include "wire/map_convert.h"

namespace psoloc {

grpc::Status store_map(ServiceContext& ctx, const v1::Map& map, v1::MapInfo* info, bool* replaced) {
  if (Status s = validate_map_name(map.name()); !s.ok()) return invalid_argument(s.error());
  if (grpc::Status s = check_map_limits(map, ctx.limits); !s.ok()) return s;
  if (Result<Map> core_map = from_proto(map); !core_map.ok()) {
    return invalid_argument(core_map.error());
  }
  Result<bool> stored = ctx.maps.put(map);
  if (!stored.ok()) {
    spdlog::error("map={} event=put_failed error=\"{}\"", map.name(), stored.error());
    return {grpc::StatusCode::INTERNAL, stored.error()};
  }
  if (*stored) ctx.prepared_maps.purge();  // the old copy's, once nobody holds it
  *info = map_info(map);
  *replaced = *stored;
  spdlog::info("map={} event=put kind={} bytes={} replaced={}", map.name(), info->kind(),
               info->size_bytes(), *stored);
  return grpc::Status::OK;
}

}  // namespace psoloc
