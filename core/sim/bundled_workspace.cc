#include "core/sim/bundled_workspace.h"

namespace psoloc {

WallMap bundled_workspace() {
  WallMap map;
  map.polygons.push_back({
      {0.0, 0.0},
      {2.5, 0.0},
      {2.5, 0.35},  // bottom inset, 0.6 m wide, 0.35 m deep
      {3.1, 0.35},
      {3.1, 0.0},
      {4.0, 0.0},
      {4.0, 2.3},  // top-right notch, 0.45 m x 0.9 m
      {3.55, 2.3},
      {3.55, 3.2},
      {0.7, 3.2},  // chamfered top-left corner
      {0.0, 2.5},
  });
  return map;
}

std::vector<Pose2> bundled_m_poses() {
  return {
      {0.8, 0.7, deg_to_rad(0.0)},     // M1
      {2.0, 1.0, deg_to_rad(15.0)},    // M2
      {3.2, 1.3, deg_to_rad(60.0)},    // M3
      {2.9, 2.3, deg_to_rad(135.0)},   // M4
      {2.2, 2.2, deg_to_rad(180.0)},   // M5, near the room centre: the most ambiguous
      {1.0, 2.0, deg_to_rad(-120.0)},  // M6
      {1.5, 1.2, deg_to_rad(-30.0)},   // M7
  };
}

Pose2 bundled_trap_pose() { return {0.7, 1.25, deg_to_rad(180.0)}; }

Pose2 bundled_trap_twin_pose() {
  // The half-turn image of P1, (3.30, 1.95, 0), polished by a pattern search on
  // Eq. (3) with P1's noise-free scan (exact distances): a true local minimum.
  return {3.316, 1.966, deg_to_rad(9.3)};
}

}  // namespace psoloc
