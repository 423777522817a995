#pragma once

// A wall map with a grid free space, small enough to spell out: the fixture of the
// tests that carry wall maps across a boundary (wire, SDK) and back.

#include <vector>

#include "core/map/wall_map.h"

namespace psoloc::testing {

// One wall and a 3 x 2 free space (0.1 m cells, origin (-1, -2) turned by
// `origin_theta`) whose cells are unknown, free, free / free, unknown, unknown.
inline WallMap wall_with_free_space(double origin_theta = 0.0) {
  WallMap walls;
  walls.segments = {Segment{{0, 0}, {1, 0}}};
  OccupancyGrid free;
  free.width = 3;
  free.height = 2;
  free.resolution_m = 0.1;
  free.origin = Pose2(-1, -2, origin_theta);
  free.cells = {-1, 0, 0, 0, -1, -1};
  walls.free_space = free;
  return walls;
}

}  // namespace psoloc::testing
