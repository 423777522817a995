#pragma once

// Wall maps as YAML:
//   type: walls
//   unit: m            # optional, default m; cm and mm are converted to m
//   polygons:          # closed chains of corners, a wall between consecutive corners
//     - [[0.0, 0.0], [4.0, 0.0], [4.0, 3.2], [0.0, 3.2]]
//   segments:          # optional free-standing walls
//     - [[1.0, 1.0], [1.5, 1.0]]
// Other top-level keys are an error (they are most likely typos). Errors name the
// file and field: "map.yaml: polygons[0][2]: expected [x, y]".

#include <filesystem>
#include <string>

#include "core/common/result.h"
#include "core/map/wall_map.h"

namespace psoloc {

Result<WallMap> load_wall_map_yaml(const std::filesystem::path& path);
// `name` prefixes errors (usually the file name).
Result<WallMap> parse_wall_map_yaml(const std::string& text, const std::string& name);

// Writes the map in metres; load_wall_map_yaml reads back exactly the same doubles.
Status save_wall_map_yaml(const std::filesystem::path& path, const WallMap& map);
std::string format_wall_map_yaml(const WallMap& map);

}  // namespace psoloc
