#include "core/scan/scan.h"

#include <cmath>
#include <string>

namespace psoloc {

bool Laser::is_return(size_t i) const {
  const float r = ranges_m[i];
  return std::isfinite(r) && r >= range_min_m && r < range_max_m;
}

namespace {

constexpr double kMaxMountOffsetM = 100.0;
constexpr double kMaxAngleIncrementRad = 2.0 * 3.14159265358979323846;  // one turn per beam
constexpr double kMaxAngleRad = 8.0 * 3.14159265358979323846;           // four turns

std::string laser_field(size_t index, const char* field) {
  return "scan.lasers[" + std::to_string(index) + "]." + field;
}

}  // namespace

Status validate(const Scan& scan) {
  if (scan.lasers.empty()) return make_error("scan has no lasers");
  for (size_t i = 0; i < scan.lasers.size(); ++i) {
    const Laser& laser = scan.lasers[i];
    if (!std::isfinite(laser.mount.x) || !std::isfinite(laser.mount.y) ||
        !std::isfinite(laser.mount.theta)) {
      return make_error(laser_field(i, "mount") + " is not finite");
    }
    // A laser is on the robot: a mount this far out is a unit or encoding error,
    // and would overflow the float wall points (found by fuzz_proto_localize_request).
    if (std::hypot(laser.mount.x, laser.mount.y) > kMaxMountOffsetM) {
      return make_error(laser_field(i, "mount") + " is " +
                        std::to_string(std::hypot(laser.mount.x, laser.mount.y)) +
                        " m from the robot centre, must be <= " + std::to_string(kMaxMountOffsetM));
    }
    // Bounded angles keep every beam angle (angle_min + i * increment) finite: a
    // finite but huge increment overflowed to inf, a NaN wall point (found by
    // fuzz_proto_localize_request).
    if (!std::isfinite(laser.angle_min_rad) || std::abs(laser.angle_min_rad) > kMaxAngleRad) {
      return make_error(laser_field(i, "angle_min") + " is " + std::to_string(laser.angle_min_rad) +
                        ", must be within +-" + std::to_string(kMaxAngleRad) + " rad");
    }
    if (!std::isfinite(laser.angle_increment_rad) || laser.angle_increment_rad <= 0.0 ||
        laser.angle_increment_rad > kMaxAngleIncrementRad) {
      return make_error(
          laser_field(i, "angle_increment") + " is " + std::to_string(laser.angle_increment_rad) +
          ", must be > 0 and <= " + std::to_string(kMaxAngleIncrementRad) + " (one turn)");
    }
    if (!std::isfinite(laser.range_min_m) || laser.range_min_m < 0.0) {
      return make_error(laser_field(i, "range_min") + " is " + std::to_string(laser.range_min_m) +
                        ", must be >= 0");
    }
    if (!std::isfinite(laser.range_max_m) || laser.range_max_m <= laser.range_min_m ||
        laser.range_max_m > kMaxLaserRangeM) {
      return make_error(laser_field(i, "range_max") + " is " + std::to_string(laser.range_max_m) +
                        ", must be > range_min and <= " + std::to_string(kMaxLaserRangeM));
    }
    if (laser.ranges_m.empty()) return make_error(laser_field(i, "ranges") + " is empty");
  }
  return Status::Ok();
}

}  // namespace psoloc
