#pragma once

// Map files of either kind, told apart by their content: a top-level `image:` key
// is a ROS map_server grid (map_server_map.h), `type: walls` a wall map
// (wall_map_yaml.h).

#include <filesystem>
#include <string>

#include "core/common/result.h"
#include "core/io/map_server_map.h"
#include "core/map/map.h"

namespace psoloc {

Result<Map> load_map(const std::filesystem::path& path);

// The same from a map file's text: `name` (the file) prefixes errors, a map_server
// image is fetched by `read_image` (resolved against `base_dir`). psoloc-server
// parses the files a client sends with it (MapService.PutMapFile).
Result<Map> parse_map(const std::string& text, const std::string& name,
                      const std::filesystem::path& base_dir, const MapImageReader& read_image);

// A WallMap is written as wall-map YAML; an OccupancyGrid as map_server YAML plus a
// .pgm of the same stem beside it.
Status save_map(const std::filesystem::path& path, const Map& map);

}  // namespace psoloc
