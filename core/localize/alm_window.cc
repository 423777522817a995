#include "core/localize/alm_window.h"

#include <cmath>

namespace psoloc {

void AlmWindow::move(const Pose2& odometry_delta) {
  for (Kept& k : poses_) k.motion_since = k.motion_since * odometry_delta;
}

void AlmWindow::push(const Pose2& pose) {
  if (scans_ <= 0) return;
  poses_.push_back({pose, Pose2()});
  // A pose is compared with at most `scans` scans back: the oldest kept one is
  // that far back once the next scan has moved it.
  while (poses_.size() > static_cast<size_t>(scans_)) poses_.pop_front();
}

AlmCheckResult AlmWindow::check(const Pose2& pose, const AlmConfig& config) const {
  if (poses_.empty()) return AlmCheckResult{true, 0.0, 0.0};
  const Kept& oldest = poses_.front();
  const double steps = static_cast<double>(poses_.size());
  AlmConfig widened = config;
  widened.max_translation_error_m *= std::sqrt(steps);
  widened.max_rotation_error_rad *= std::sqrt(steps);
  return check_motion(oldest.pose, pose, oldest.motion_since, widened);
}

}  // namespace psoloc
