#pragma once

// Map (WallMap | OccupancyGrid) <-> core Map. The name lives only on the wire and in
// the map store; the core map has none.

#include <cstdint>
#include <string>

#include "core/common/result.h"
#include "core/map/map.h"
#include "psoloc/v1/map_service.pb.h"

namespace psoloc {

v1::Map to_proto(const Map& map, const std::string& name);

// Validates every field; errors name the path, e.g. "map.grid.resolution is -0.05,
// must be > 0", "map.walls.polygons[0] has 2 corners, must be >= 3".
Result<Map> from_proto(const v1::Map& map);

// The sizes limit checks look at before converting (cheap: no allocation).
struct MapSize {
  uint64_t cells = 0;     // width * height of a grid, or of a wall map's free_space
  uint64_t segments = 0;  // walls of a wall map (polygon edges + free segments)
};
MapSize map_size(const v1::Map& map);

// Summary for ListMaps / PutMap.
v1::MapInfo map_info(const v1::Map& map);

}  // namespace psoloc
