#include "core/localize/prepared_map.h"

#include <utility>

namespace psoloc {

Result<std::shared_ptr<const PreparedMap>> prepare_map(Map map, const DistanceConfig& config) {
  if (Status s = validate(map); !s.ok()) return make_error("map: " + s.error());
  auto distance = make_nearest_wall_distance(map, config);
  if (!distance.ok()) return make_error("map: " + distance.error());
  auto prepared = std::make_shared<PreparedMap>();
  prepared->space = make_search_space(map);
  prepared->map = std::move(map);
  prepared->distance_config = config;
  prepared->distance = std::move(distance).value();
  return std::shared_ptr<const PreparedMap>(std::move(prepared));
}

bool same_distance_structure(const DistanceConfig& a, const DistanceConfig& b) {
  if (a.mode != b.mode) return false;
  switch (a.mode) {
    case DistanceMode::kEquidistantPoints:
      return a.point_spacing_m == b.point_spacing_m;
    case DistanceMode::kExactSegments:
      return true;
    case DistanceMode::kDistanceField:
      return a.field_resolution_m == b.field_resolution_m && a.field_margin_m == b.field_margin_m;
  }
  return false;
}

}  // namespace psoloc
