#pragma once

// Pose2: a rigid transform in SE(2), (x, y, theta). As a robot pose it maps the
// robot frame into the world frame. Composition a * b applies b in a's frame.

#include <Eigen/Core>
#include <cmath>

#include "core/geometry/angle.h"

namespace psoloc {

struct Pose2 {
  double x = 0.0;      // m
  double y = 0.0;      // m
  double theta = 0.0;  // rad, counter-clockwise, kept in (-pi, pi] by the operations below

  Pose2() = default;
  Pose2(double x_m, double y_m, double theta_rad) : x(x_m), y(y_m), theta(theta_rad) {}

  Eigen::Vector2d translation() const { return {x, y}; }

  // This * other.
  Pose2 operator*(const Pose2& other) const {
    const double c = std::cos(theta);
    const double s = std::sin(theta);
    return {x + c * other.x - s * other.y, y + s * other.x + c * other.y,
            normalize_angle(theta + other.theta)};
  }

  Pose2 inverse() const {
    const double c = std::cos(theta);
    const double s = std::sin(theta);
    return {-c * x - s * y, s * x - c * y, normalize_angle(-theta)};
  }

  // Maps a point from this pose's frame into the parent frame.
  Eigen::Vector2d operator*(const Eigen::Vector2d& p) const {
    const double c = std::cos(theta);
    const double s = std::sin(theta);
    return {x + c * p.x() - s * p.y(), y + s * p.x() + c * p.y()};
  }

  // The motion from `from` to `to`, expressed in `from`'s frame: from^-1 * to.
  static Pose2 between(const Pose2& from, const Pose2& to) { return from.inverse() * to; }

  double translation_norm() const { return std::hypot(x, y); }
};

inline bool operator==(const Pose2& a, const Pose2& b) {
  return a.x == b.x && a.y == b.y && a.theta == b.theta;
}

}  // namespace psoloc
