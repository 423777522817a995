#pragma once

// Obstacles in front of the robot (paper section 3.3.5): things the LIDAR sees but
// the a priori map does not have. Added to the simulator's RayWorld only, never to
// the localizer's map.

#include <string_view>

#include "core/common/result.h"
#include "core/geometry/pose2.h"
#include "core/sim/lidar_simulator.h"

namespace psoloc {

enum class ObstacleKind {
  kNone,
  kMinor,   // chair legs: four 2 cm radius circles on a 0.40 m square
  kMedium,  // human feet: two 0.10 x 0.25 m boxes, 0.10 m apart, toes to the robot
  kMajor,   // overturned chair: a 0.50 x 0.50 m box
};

// "none", "minor", "medium" or "major".
Result<ObstacleKind> obstacle_kind_by_name(std::string_view name);
const char* obstacle_kind_name(ObstacleKind kind);

// Adds the obstacle centred on the robot's heading line, its near face
// `distance_m` ahead of the robot centre (so 0.5, 1.5, 3 m as in the paper), to
// `world`. kNone adds nothing.
void add_obstacle(RayWorld& world, ObstacleKind kind, const Pose2& robot_pose, double distance_m);

}  // namespace psoloc
