#pragma once

// Scan: one or more lasers fired at (about) the same time, with the field meanings
// of sensor_msgs/LaserScan. Beam i of a laser points at angle_min + i * angle_increment
// in the laser frame; the laser frame sits at `mount` in the robot frame.

#include <vector>

#include "core/common/result.h"
#include "core/geometry/pose2.h"
#include "rules/scan_rules.h"

namespace psoloc {

// The largest range_max a laser may have (rules/scan_rules.h).
inline constexpr double kMaxLaserRangeM = scan_rules::kMaxRangeM;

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

// Checks every field with the scan rules the SDK and the wire use too
// (rules/scan_rules.h): at least one laser with at least one beam, a finite mount
// within kMaxMountOffsetM, bounded angles, 0 <= range_min < range_max <= kMaxLaserRangeM,
// no negative reading (NaN and +-inf readings are legal: no return). The message names
// the field, e.g. "scan.lasers[1].angle_increment is 0, must be > 0 and <= 6.28... rad".
Status validate(const Scan& scan);

}  // namespace psoloc
