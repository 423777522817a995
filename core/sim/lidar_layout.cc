#include "core/sim/lidar_layout.h"

#include <algorithm>
#include <cmath>

namespace psoloc {

LidarLayout pepper_lidar_layout() {
  LaserSpec base;
  base.angle_min_rad = deg_to_rad(-28.0);
  base.angle_increment_rad = deg_to_rad(4.0);
  base.beam_count = 15;
  base.range_min_m = 0.05;
  base.range_max_m = 5.0;
  LidarLayout layout{"pepper", {base, base, base}};
  layout.lasers[0].mount = Pose2(0.06, 0.0, 0.0);                 // front
  layout.lasers[1].mount = Pose2(0.0, 0.05, deg_to_rad(90.0));    // left
  layout.lasers[2].mount = Pose2(0.0, -0.05, deg_to_rad(-90.0));  // right
  return layout;
}

LidarLayout single270_lidar_layout() {
  LaserSpec spec;
  spec.angle_min_rad = deg_to_rad(-135.0);
  spec.angle_increment_rad = deg_to_rad(1.0);
  spec.beam_count = 271;
  spec.range_min_m = 0.05;
  spec.range_max_m = 10.0;
  return {"single270", {spec}};
}

LidarLayout flaser180_lidar_layout() {
  LaserSpec spec;
  spec.angle_min_rad = -kPi / 2.0;
  spec.angle_increment_rad = kPi / 180.0;  // the FLASER n = 180 convention
  spec.beam_count = 180;
  spec.range_min_m = 0.0;
  spec.range_max_m = 80.0;
  return {"flaser180", {spec}};
}

Result<LidarLayout> lidar_layout_by_name(std::string_view name) {
  if (name == "pepper") return pepper_lidar_layout();
  if (name == "single270") return single270_lidar_layout();
  if (name == "flaser180") return flaser180_lidar_layout();
  return make_error("unknown lidar layout '" + std::string(name) +
                    "' (expected pepper, single270 or flaser180)");
}

Laser make_laser(const LaserSpec& spec) {
  Laser laser;
  laser.mount = spec.mount;
  laser.angle_min_rad = spec.angle_min_rad;
  laser.angle_increment_rad = spec.angle_increment_rad;
  laser.range_min_m = spec.range_min_m;
  laser.range_max_m = spec.range_max_m;
  laser.ranges_m.assign(static_cast<size_t>(std::max(spec.beam_count, 0)),
                        static_cast<float>(spec.range_max_m));
  return laser;
}

Status validate(const LidarLayout& layout) {
  if (layout.lasers.empty()) return make_error("layout.lasers is empty");
  for (size_t i = 0; i < layout.lasers.size(); ++i) {
    const LaserSpec& l = layout.lasers[i];
    const std::string where = "layout.lasers[" + std::to_string(i) + "].";
    if (l.beam_count < 1) return make_error(where + "beam_count must be >= 1");
    if (!(l.angle_increment_rad > 0.0) || !std::isfinite(l.angle_increment_rad)) {
      return make_error(where + "angle_increment_rad must be > 0");
    }
    if (!std::isfinite(l.angle_min_rad)) return make_error(where + "angle_min_rad is not finite");
    if (!std::isfinite(l.mount.x) || !std::isfinite(l.mount.y) || !std::isfinite(l.mount.theta)) {
      return make_error(where + "mount is not finite");
    }
    if (!(l.range_min_m >= 0.0) || !(l.range_max_m > l.range_min_m) ||
        !std::isfinite(l.range_max_m)) {
      return make_error(where + "needs 0 <= range_min_m < range_max_m (finite)");
    }
  }
  return Status::Ok();
}

}  // namespace psoloc
