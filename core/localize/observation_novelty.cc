#include "core/localize/observation_novelty.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/geometry/angle.h"

namespace psoloc {

ObservationNovelty::ObservationNovelty(double cell_m, size_t memory_scans)
    : cell_m_(cell_m), memory_scans_(memory_scans) {}

void ObservationNovelty::reset() {
  pose_ = Pose2();
  viewpoints_.clear();
}

double ObservationNovelty::observe(const std::vector<Eigen::Vector2f>& robot_points,
                                   const Pose2& delta) {
  pose_ = pose_ * delta;
  if (robot_points.empty()) return 0.0;
  // The lever of a turn: the median range of the wall points.
  std::vector<float> ranges;
  ranges.reserve(robot_points.size());
  for (const Eigen::Vector2f& p : robot_points) ranges.push_back(p.norm());
  const auto mid = ranges.begin() + static_cast<std::ptrdiff_t>(ranges.size() / 2);
  std::nth_element(ranges.begin(), mid, ranges.end());
  const double lever_m = *mid;
  double nearest = std::numeric_limits<double>::infinity();
  for (const Pose2& v : viewpoints_) {
    const double moved = std::hypot(pose_.x - v.x, pose_.y - v.y) +
                         lever_m * std::abs(angle_diff(pose_.theta, v.theta));
    nearest = std::min(nearest, moved);
  }
  if (memory_scans_ > 0) {
    viewpoints_.push_back(pose_);
    while (viewpoints_.size() > memory_scans_) viewpoints_.pop_front();
  }
  return std::min(1.0, nearest / cell_m_);
}

}  // namespace psoloc
