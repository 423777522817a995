#pragma once

// LidarLayout: the simulated robot's lasers (mounts, beam geometry, limits).

#include <string>
#include <string_view>
#include <vector>

#include "core/common/result.h"
#include "core/geometry/pose2.h"
#include "core/scan/scan.h"

namespace psoloc {

struct LaserSpec {
  Pose2 mount;                       // laser frame in the robot frame (m, m, rad)
  double angle_min_rad = 0.0;        // beam 0, laser frame
  double angle_increment_rad = 0.0;  // > 0
  int beam_count = 0;
  double range_min_m = 0.0;  // a reading below this is no return
  double range_max_m = 0.0;  // the sensor limit; misses are reported as this
};

struct LidarLayout {
  std::string name;
  std::vector<LaserSpec> lasers;
};

// Pepper's three LIDARs (paper section 2.1): front at (0.06, 0) yaw 0, left at
// (0, 0.05) yaw +90 deg, right at (0, -0.05) yaw -90 deg (our choice: Pepper's base
// lasers sit a few cm from the centre; the paper gives no offsets). Each has 15
// segments of 4 deg (-28..+28 deg), range_max 5 m. The paper's usable 3.5 m and
// central 11 beams (44 deg FOV) are applied by BeamSelection, not here.
LidarLayout pepper_lidar_layout();
// A generic single scanner at the robot centre: 270 deg FOV at 1 deg (271 beams), 10 m.
LidarLayout single270_lidar_layout();
// A SICK-like front laser as in the CARMEN FLASER logs: 180 beams from -90 deg at
// 1 deg, 80 m, at the robot centre.
LidarLayout flaser180_lidar_layout();

// "pepper", "single270" or "flaser180".
Result<LidarLayout> lidar_layout_by_name(std::string_view name);

// A Laser with the spec's geometry and every reading set to range_max (no return).
Laser make_laser(const LaserSpec& spec);

// Checks beam_count >= 1, angle_increment > 0, 0 <= range_min < range_max, finite mount.
Status validate(const LidarLayout& layout);

}  // namespace psoloc
