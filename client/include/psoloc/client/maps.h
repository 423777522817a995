#pragma once

// Plain map types of the MapService, mirroring proto/psoloc/v1/map_service.proto.
// Most robot programs never build one: Client::put_map_file uploads a map file.

#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "psoloc/client/types.h"

namespace psoloc::client {

struct Point2 {
  double x = 0.0;  // m, map frame
  double y = 0.0;  // m, map frame
};

struct WallSegment {
  Point2 a;
  Point2 b;
};

// An occupancy grid with nav_msgs/OccupancyGrid semantics.
struct OccupancyGrid {
  uint32_t width = 0;         // cells
  uint32_t height = 0;        // cells
  double resolution_m = 0.0;  // m per cell, > 0
  Pose2 origin;               // pose of the lower-left corner of cell (0, 0), map frame
  // Row-major from the bottom row (lowest y) up, width * height cells: -1 unknown,
  // 0..100 occupancy percent.
  std::vector<int8_t> cells;
  uint32_t occupied_threshold_pct = 0;  // at or above is a wall (0 = the server's 65)
  uint32_t free_threshold_pct = 0;      // at or below is free space (0 = the server's 20)
};

// The paper's a priori map of corners.
struct WallMap {
  // Closed chains of corners (a wall joins consecutive corners and the last to the
  // first); the largest is the outer boundary, the others are pillars.
  std::vector<std::vector<Point2>> polygons;
  std::vector<WallSegment> segments;  // free-standing walls
  // Where a robot can be: this raster's free cells. Absent: inside the largest
  // polygon. `psoloc map build --walls` fills it from the scans' free rays.
  std::optional<OccupancyGrid> free_space;
};

struct Map {
  std::string name;  // 1-128 characters of [A-Za-z0-9._-], not "." or ".."
  std::variant<WallMap, OccupancyGrid> content;
};

// What the server says about a stored map.
struct MapInfo {
  std::string name;
  std::string kind;         // "walls" or "grid"
  uint64_t size_bytes = 0;  // serialized size
  uint32_t walls = 0;       // wall segments (wall maps)
  uint32_t width = 0;       // cells (grids)
  uint32_t height = 0;      // cells (grids)
  double resolution_m = 0;  // m per cell (grids)
};

struct PutMapResult {
  MapInfo info;
  bool replaced = false;  // a map of that name existed and was replaced
};

}  // namespace psoloc::client
