#pragma once

// The planar cross product: the z of (a, 0) x (b, 0). Positive when b turns
// counter-clockwise from a, zero when they are parallel; the ray and segment tests
// of the simulator take their sides from its sign.

#include <Eigen/Core>

namespace psoloc {

inline double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

}  // namespace psoloc
