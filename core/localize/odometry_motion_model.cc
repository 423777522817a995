#include "core/localize/odometry_motion_model.h"

#include <algorithm>
#include <cmath>

namespace psoloc {

Pose2 sample_odometry_motion(const Pose2& particle, const Pose2& delta, const OdometryNoise& noise,
                             Rng& rng) {
  const double trans = std::hypot(delta.x, delta.y);
  // Rotating in place: no meaningful heading of travel (amcl uses the same 1 cm).
  const double rot1 = trans < 0.01 ? 0.0 : std::atan2(delta.y, delta.x);
  const double rot2 = angle_diff(delta.theta, rot1);
  const double rot1_noise = std::min(std::abs(rot1), std::abs(angle_diff(kPi, rot1)));
  const double rot2_noise = std::min(std::abs(rot2), std::abs(angle_diff(kPi, rot2)));
  const double rot1_hat =
      angle_diff(rot1, rng.normal(0.0, std::sqrt(noise.alpha1 * rot1_noise * rot1_noise +
                                                 noise.alpha2 * trans * trans)));
  const double trans_hat =
      trans - rng.normal(0.0, std::sqrt(noise.alpha3 * trans * trans +
                                        noise.alpha4 *
                                            (rot1_noise * rot1_noise + rot2_noise * rot2_noise)));
  const double rot2_hat =
      angle_diff(rot2, rng.normal(0.0, std::sqrt(noise.alpha1 * rot2_noise * rot2_noise +
                                                 noise.alpha2 * trans * trans)));
  const double heading = particle.theta + rot1_hat;
  return {particle.x + trans_hat * std::cos(heading), particle.y + trans_hat * std::sin(heading),
          normalize_angle(heading + rot2_hat)};
}

}  // namespace psoloc
