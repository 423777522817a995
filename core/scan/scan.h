#pragma once

// Scan: one or more lasers fired at (about) the same time, with the field meanings
// of sensor_msgs/LaserScan. Beam i of a laser points at angle_min + i * angle_increment
// in the laser frame; the laser frame sits at `mount` in the robot frame.

#include <vector>

#include "core/common/result.h"
#include "core/geometry/pose2.h"

namespace psoloc {

// The largest range_max a laser may have: far beyond any 2D LIDAR, and it keeps
// every wall point in float range.
inline constexpr double kMaxLaserRangeM = 1.0e5;

struct Laser {
  Pose2 mount;                       // laser frame in the robot frame (m, m, rad)
  double angle_min_rad = 0.0;        // angle of beam 0 in the laser frame
  double angle_increment_rad = 0.0;  // > 0, counter-clockwise
  double range_min_m = 0.0;          // a reading below this is no return
  double range_max_m = 0.0;          // a reading at or beyond this is no return
  std::vector<float> ranges_m;

  double beam_angle(size_t i) const {
    return angle_min_rad + static_cast<double>(i) * angle_increment_rad;
  }
  // True when reading i is a usable return: finite, >= range_min and < range_max.
  bool is_return(size_t i) const;
};

struct Scan {
  double timestamp_s = 0.0;  // the scan's own clock (log or robot time)
  std::vector<Laser> lasers;
};

// Checks every field: at least one laser with at least one beam, finite mount,
// angle_increment > 0, 0 <= range_min < range_max <= kMaxLaserRangeM. NaN and inf *readings* are
// legal (they mean no return). The message names the field, e.g. "scan.lasers[1].angle_increment is
// 0, must be > 0".
Status validate(const Scan& scan);

}  // namespace psoloc
