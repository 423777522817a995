#include "core/sim/odometry_noise.h"

#include <cmath>

namespace psoloc {

Pose2 noisy_odometry_delta(const Pose2& true_delta, const OdometryNoiseParams& params, Rng& rng) {
  if (!params.slip && !params.drift) return true_delta;
  const double trans = true_delta.translation_norm();
  // Pure rotations have no meaningful travel direction: rot1 = 0.
  const double rot1 = trans > 1e-9 ? std::atan2(true_delta.y, true_delta.x) : 0.0;
  const double rot2 = normalize_angle(true_delta.theta - rot1);

  double t = trans;
  double r1 = rot1;
  double r2 = rot2;
  if (params.drift) {
    t *= 1.0 + params.drift_translation_scale;
    r1 *= 1.0 + params.drift_rotation_scale;
    r2 *= 1.0 + params.drift_rotation_scale;
    // The heading bias accrues along the travel: half before, half after.
    r1 += 0.5 * params.drift_rotation_rad_per_m * trans;
    r2 += 0.5 * params.drift_rotation_rad_per_m * trans;
  }
  if (params.slip) {
    t += rng.normal(0.0, params.slip_translation_per_m * trans);
    const double s1 =
        params.slip_rotation_per_rad * std::abs(rot1) + 0.5 * params.slip_rotation_per_m * trans;
    const double s2 =
        params.slip_rotation_per_rad * std::abs(rot2) + 0.5 * params.slip_rotation_per_m * trans;
    r1 += rng.normal(0.0, s1);
    r2 += rng.normal(0.0, s2);
  }
  return {t * std::cos(r1), t * std::sin(r1), normalize_angle(r1 + r2)};
}

}  // namespace psoloc
