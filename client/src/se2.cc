#include "psoloc/client/se2.h"

#include <cmath>

namespace psoloc::client {

double normalize_angle(double angle_rad) {
  if (!std::isfinite(angle_rad)) return angle_rad;
  double a = std::remainder(angle_rad, 2.0 * M_PI);  // [-pi, pi]
  if (a <= -M_PI) a += 2.0 * M_PI;
  return a;
}

Pose2 compose(const Pose2& a, const Pose2& b) {
  const double c = std::cos(a.theta);
  const double s = std::sin(a.theta);
  return {a.x + c * b.x - s * b.y, a.y + s * b.x + c * b.y, normalize_angle(a.theta + b.theta)};
}

Pose2 inverse(const Pose2& a) {
  const double c = std::cos(a.theta);
  const double s = std::sin(a.theta);
  return {-c * a.x - s * a.y, s * a.x - c * a.y, normalize_angle(-a.theta)};
}

Pose2 between(const Pose2& from, const Pose2& to) { return compose(inverse(from), to); }

OdometryDelta compose(const OdometryDelta& first, const OdometryDelta& second) {
  return to_delta(compose(to_pose(first), to_pose(second)));
}

}  // namespace psoloc::client
