#include "tools/lab/real/reference_blend.h"

#include <cmath>
#include <limits>
#include <string>

#include "core/geometry/angle.h"

namespace psoloc {

Result<BlendedReference> blend_reference(const std::vector<std::optional<Pose2>>& direct,
                                         const std::vector<Pose2>& odometry) {
  const size_t n = direct.size();
  if (odometry.size() != n) {
    return make_error("reference: " + std::to_string(n) + " scans but " +
                      std::to_string(odometry.size()) + " odometry poses");
  }
  std::vector<size_t> referenced;
  for (size_t i = 0; i < n; ++i) {
    if (direct[i]) referenced.push_back(i);
  }
  if (referenced.empty()) return make_error("reference: no scan has a reference pose");

  std::vector<double> motion_done(n, 0.0);
  for (size_t i = 1; i < n; ++i) {
    const Pose2 step = Pose2::between(odometry[i - 1], odometry[i]);
    motion_done[i] =
        motion_done[i - 1] + step.translation_norm() + kMetresPerRadian * std::abs(step.theta);
  }
  const auto extrapolate = [&](size_t from, size_t to) {
    return *direct[from] * Pose2::between(odometry[from], odometry[to]);
  };

  constexpr double kUnbounded = std::numeric_limits<double>::infinity();
  BlendedReference out;
  out.pose.resize(n);
  out.spread_m.assign(n, 0.0);
  out.spread_rad.assign(n, 0.0);
  size_t k = 0;  // referenced[k] is the last one <= i, or the first
  for (size_t i = 0; i < n; ++i) {
    while (k + 1 < referenced.size() && referenced[k + 1] <= i) ++k;
    const size_t before = referenced[k];
    if (direct[i]) {
      out.pose[i] = *direct[i];
    } else if (before > i || k + 1 == referenced.size()) {
      out.pose[i] = extrapolate(before, i);
      out.spread_m[i] = kUnbounded;
      out.spread_rad[i] = kUnbounded;
    } else {
      const size_t after = referenced[k + 1];
      const Pose2 forward = extrapolate(before, i);
      const Pose2 backward = extrapolate(after, i);
      const double span = motion_done[after] - motion_done[before];
      const double w = span > 0.0
                           ? (motion_done[i] - motion_done[before]) / span
                           : static_cast<double>(i - before) / static_cast<double>(after - before);
      const double turn = normalize_angle(backward.theta - forward.theta);
      out.pose[i] =
          Pose2(forward.x + w * (backward.x - forward.x), forward.y + w * (backward.y - forward.y),
                normalize_angle(forward.theta + w * turn));
      out.spread_m[i] = std::hypot(backward.x - forward.x, backward.y - forward.y);
      out.spread_rad[i] = std::abs(turn);
    }
  }
  return out;
}

}  // namespace psoloc
