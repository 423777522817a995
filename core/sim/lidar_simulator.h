#pragma once

// Ray casting for the simulator: what each simulated laser beam hits in a world of
// wall segments and round obstacles.

#include <Eigen/Core>
#include <vector>

#include "core/geometry/pose2.h"
#include "core/map/segment.h"
#include "core/map/wall_map.h"
#include "core/scan/scan.h"
#include "core/sim/lidar_layout.h"

namespace psoloc {

struct Circle {
  Eigen::Vector2d center;  // m
  double radius_m = 0.0;
};

// Everything a beam can hit: walls (of the perturbed workspace) and obstacles.
struct RayWorld {
  std::vector<Segment> segments;
  std::vector<Circle> circles;

  static RayWorld from_walls(const WallMap& map) { return {map.walls(), {}}; }
};

// Distance along the ray origin + t * (cos angle, sin angle) to the first hit with
// t in (0, max_range_m], or +infinity when nothing is hit. O(segments + circles).
double cast_ray(const RayWorld& world, const Eigen::Vector2d& origin, double angle_rad,
                double max_range_m);

// One scan from the robot at `robot_pose` (world frame): every laser of the layout
// fires its beams; a beam that hits nothing within range_max reads range_max (no
// return), as do hits closer than range_min. Deterministic, noise-free.
Scan simulate_scan(const RayWorld& world, const Pose2& robot_pose, const LidarLayout& layout,
                   double timestamp_s = 0.0);

}  // namespace psoloc
