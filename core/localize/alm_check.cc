#include "core/localize/alm_check.h"

#include <cmath>

namespace psoloc {

AlmCheckResult check_motion(const Pose2& previous, const Pose2& current, const Pose2& odometry,
                            const AlmConfig& config) {
  const Pose2 estimated = Pose2::between(previous, current);
  AlmCheckResult result;
  if (config.check == AlmCheck::kSe2) {
    result.translation_error_m = std::hypot(estimated.x - odometry.x, estimated.y - odometry.y);
    result.rotation_error_rad = std::abs(angle_diff(estimated.theta, odometry.theta));
  } else {
    // Algorithm 4 lines 9-12: differences of displacement lengths and rotation magnitudes.
    result.translation_error_m =
        std::abs(estimated.translation_norm() - odometry.translation_norm());
    result.rotation_error_rad = std::abs(std::abs(estimated.theta) - std::abs(odometry.theta));
  }
  result.passed = result.translation_error_m < config.max_translation_error_m &&
                  result.rotation_error_rad < config.max_rotation_error_rad;
  return result;
}

}  // namespace psoloc
