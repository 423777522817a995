#pragma once

// Synthetic building-scale wall maps for the global-search tests.

#include "core/map/wall_map.h"

namespace psoloc::testing {

// 30 x 20 m, four rooms of different sizes joined by doors, a pillar and a
// free-standing wall: ~600 m^2, about 50x the paper's room.
inline WallMap multi_room_building() {
  WallMap map;
  map.polygons.push_back({{0, 0}, {30, 0}, {30, 20}, {0, 20}});
  map.polygons.push_back({{5, 15}, {6, 15}, {6, 16}, {5, 16}});  // pillar
  map.segments = {
      {{10, 0}, {10, 8}},   {{10, 10}, {10, 20}},  // door at y 8..10
      {{18, 0}, {18, 14}},  {{18, 16}, {18, 20}},  // door at y 14..16
      {{18, 12}, {24, 12}}, {{26, 12}, {30, 12}},  // door at x 24..26
      {{2, 6}, {6, 6}},                            // a free-standing wall
  };
  return map;
}

// A plain 12 x 6 m room: every pose has an equally good twin rotated by 180 deg.
inline WallMap symmetric_room() {
  WallMap map;
  map.polygons.push_back({{0, 0}, {12, 0}, {12, 6}, {0, 6}});
  return map;
}

}  // namespace psoloc::testing
