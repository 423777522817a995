#pragma once

// Map files of either kind, told apart by their content: a top-level `image:` key
// is a ROS map_server grid (map_server_map.h), `type: walls` a wall map
// (wall_map_yaml.h).

#include <filesystem>

#include "core/common/result.h"
#include "core/map/map.h"

namespace psoloc {

Result<Map> load_map(const std::filesystem::path& path);

// A WallMap is written as wall-map YAML; an OccupancyGrid as map_server YAML plus a
// .pgm of the same stem beside it.
Status save_map(const std::filesystem::path& path, const Map& map);

}  // namespace psoloc
