#pragma once

// Wall maps as YAML:
//   type: walls
//   unit: m            # optional, default m; cm and mm are converted to m
//   polygons:          # closed chains of corners, a wall between consecutive corners
//     - [[0.0, 0.0], [4.0, 0.0], [4.0, 3.2], [0.0, 3.2]]
//   segments:          # optional free-standing walls
//     - [[1.0, 1.0], [1.5, 1.0]]
//   free_space:        # optional: where the robot can be (default: inside the largest polygon)
//     resolution: 0.05 # cell side
//     origin: [-1.0, -1.0, 0.0]   # lower-left corner of cell (0, 0): x, y, yaw (rad)
//     size: [4, 3]     # width, height in cells
//     runs: [1, 2, 5, 4]  # cells row-major from the bottom row, alternating not-free and
//                      # free, starting with not-free; the runs add up to width x height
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
