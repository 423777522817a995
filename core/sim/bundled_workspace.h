#pragma once

// The bundled workspace: a reconstruction of the paper's 4 x 3.2 m lab of wooden
// boards (Figures 4, 6 and 14), with its path M1..M7 and a trap-prone pose P1.
//
// The paper gives no corner coordinates, so this is our plausible reconstruction,
// not the paper's data: a 4.0 x 3.2 m room, base frame at the lower-left corner,
// with a 0.6 m wide, 0.35 m deep box inset on the bottom wall, a 0.45 x 0.9 m notch
// in the top-right corner and a 0.7 m chamfer at the top-left. No rigid motion maps
// the room onto itself, but through Pepper's three narrow (44 deg, 3.5 m) LIDARs
// most of what the robot sees is flat rectangle wall, so poses have look-alikes:
// with Table 1's PSO about half of the single runs end in a local minimum (measured
// with psoloc bench paper), as the paper's vanilla PSO does.

#include <vector>

#include "core/geometry/pose2.h"
#include "core/map/wall_map.h"

namespace psoloc {

// One closed polygon, 11 corners, counter-clockwise, metres.
WallMap bundled_workspace();

// The seven M-poses of the path, M1..M7 (x m, y m, theta rad), at least 0.6 m from
// every wall. Path length about 6.6 m, total turning about 330 deg.
std::vector<Pose2> bundled_m_poses();

// P1: the robot faces the left wall from 0.7 m, with the bottom wall 1.25 m to its
// left. Table 1's vanilla PSO ends in the twin below in about half of the runs.
Pose2 bundled_trap_pose();

// The local optimum of P1: its image under the half turn about the room centre,
// facing the right wall below the notch, where the three lasers see nearly the
// same flat walls (fitness ~0.04 m against ~0 at P1).
Pose2 bundled_trap_twin_pose();

}  // namespace psoloc
