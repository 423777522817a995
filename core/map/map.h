#pragma once

// Map: what a localizer runs against, either a wall map or an occupancy grid.

#include <variant>

#include "core/map/occupancy_grid.h"
#include "core/map/wall_map.h"

namespace psoloc {

using Map = std::variant<WallMap, OccupancyGrid>;

inline bool is_wall_map(const Map& map) { return std::holds_alternative<WallMap>(map); }

Status validate(const Map& map);

}  // namespace psoloc
