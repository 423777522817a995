#include "core/eval/localization_metrics.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace psoloc {

double PoseError::translation_m() const { return std::hypot(dx_m, dy_m); }

PoseError pose_error(const Pose2& estimate, const Pose2& truth) {
  return {std::abs(estimate.x - truth.x), std::abs(estimate.y - truth.y),
          std::abs(angle_diff(estimate.theta, truth.theta))};
}

bool within_tolerance(const PoseError& error, const PoseTolerance& tolerance) {
  return error.translation_m() <= tolerance.translation_m &&
         error.dtheta_rad <= tolerance.rotation_rad;
}

bool within_tolerance(const Pose2& estimate, const Pose2& truth, const PoseTolerance& tolerance) {
  return within_tolerance(pose_error(estimate, truth), tolerance);
}

bool is_trapped(const PoseError& error, const PoseTolerance& tolerance) {
  return !within_tolerance(error, tolerance);
}

ErrorSummary summarize_errors(std::span<const PoseError> errors, std::span<const int> repeats) {
  assert(errors.size() == repeats.size());
  ErrorSummary s;
  s.count = static_cast<int>(errors.size());
  if (errors.empty()) return s;
  for (size_t i = 0; i < errors.size(); ++i) {
    const PoseError& e = errors[i];
    s.mean_dx_cm += 100.0 * e.dx_m;
    s.mean_dy_cm += 100.0 * e.dy_m;
    s.mean_dtheta_deg += rad_to_deg(e.dtheta_rad);
    s.mean_translation_cm += 100.0 * e.translation_m();
    s.max_translation_cm = std::max(s.max_translation_cm, 100.0 * e.translation_m());
    s.max_dtheta_deg = std::max(s.max_dtheta_deg, rad_to_deg(e.dtheta_rad));
    s.mean_repeats += repeats[i];
    if (is_trapped(e)) ++s.traps;
  }
  const double n = static_cast<double>(errors.size());
  s.mean_dx_cm /= n;
  s.mean_dy_cm /= n;
  s.mean_dtheta_deg /= n;
  s.mean_translation_cm /= n;
  s.mean_repeats /= n;
  s.quality_qe = (s.mean_dx_cm + s.mean_dy_cm + s.mean_dtheta_deg + s.mean_repeats) / 4.0;
  return s;
}

}  // namespace psoloc
