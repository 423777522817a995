#include "ros/bridge/laser_from_scan.h"

#include <algorithm>
#include <utility>

namespace psoloc::bridge {

client::Laser laser_from_scan(LaserScanFields fields, const client::Pose2& mount) {
  client::Laser laser;
  laser.mount = mount;
  laser.range_min_m = fields.range_min_m;
  laser.range_max_m = fields.range_max_m;
  laser.angle_min_rad = fields.angle_min_rad;
  laser.angle_increment_rad = fields.angle_increment_rad;
  if (fields.angle_increment_rad < 0.0 && !fields.ranges_m.empty()) {
    const double last = static_cast<double>(fields.ranges_m.size() - 1);
    laser.angle_min_rad = fields.angle_min_rad + last * fields.angle_increment_rad;
    laser.angle_increment_rad = -fields.angle_increment_rad;
    std::reverse(fields.ranges_m.begin(), fields.ranges_m.end());
  }
  laser.ranges_m = std::move(fields.ranges_m);
  return laser;
}

}  // namespace psoloc::bridge
