#pragma once

#include <Eigen/Core>

namespace psoloc {

// A straight wall from a to b, in map coordinates (m).
struct Segment {
  Eigen::Vector2d a;
  Eigen::Vector2d b;

  double length() const { return (b - a).norm(); }
};

// Euclidean distance from p to the closest point of the segment. O(1).
double distance_to_segment(const Eigen::Vector2d& p, const Segment& segment);

}  // namespace psoloc
