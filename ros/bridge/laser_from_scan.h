#pragma once

// A sensor_msgs/LaserScan's fields as a psoloc laser. psoloc needs beams in
// counter-clockwise order (angle_increment > 0); a scan published clockwise (a
// negative increment, as some drivers do) is the same beams listed from the other
// end, so it is reversed instead of refused. Everything else is copied as is: the
// SDK validates the scan and names the bad field.

#include <vector>

#include "psoloc/client/types.h"

namespace psoloc::bridge {

struct LaserScanFields {
  double angle_min_rad = 0.0;
  double angle_increment_rad = 0.0;
  double range_min_m = 0.0;
  double range_max_m = 0.0;
  std::vector<float> ranges_m;
};

client::Laser laser_from_scan(LaserScanFields fields, const client::Pose2& mount);

}  // namespace psoloc::bridge
