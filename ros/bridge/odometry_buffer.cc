#include "ros/bridge/odometry_buffer.h"

#include <algorithm>
#include <cmath>

#include "psoloc/client/se2.h"

namespace psoloc::bridge {

OdometryBuffer::OdometryBuffer(double history_s) : history_s_(std::max(history_s, 0.0)) {}

bool OdometryBuffer::add(double stamp_s, const client::Pose2& odom_pose) {
  if (!std::isfinite(stamp_s) || !std::isfinite(odom_pose.x) || !std::isfinite(odom_pose.y) ||
      !std::isfinite(odom_pose.theta)) {
    return false;
  }
  if (!samples_.empty()) {
    if (stamp_s < samples_.back().stamp_s) return false;
    if (stamp_s == samples_.back().stamp_s) samples_.pop_back();
  }
  samples_.push_back({stamp_s, odom_pose});
  // Keep one sample at or before (newest - history) so that moment still interpolates.
  while (samples_.size() > 2 && samples_[1].stamp_s <= stamp_s - history_s_) samples_.pop_front();
  return true;
}

OdometryAt OdometryBuffer::at(double stamp_s) const {
  if (samples_.empty() || stamp_s > samples_.back().stamp_s) return {OdometryLookup::kNotYet, {}};
  if (stamp_s < samples_.front().stamp_s) return {OdometryLookup::kTooOld, {}};
  const auto after =
      std::lower_bound(samples_.begin(), samples_.end(), stamp_s,
                       [](const Sample& sample, double stamp) { return sample.stamp_s < stamp; });
  if (after->stamp_s == stamp_s) return {OdometryLookup::kReady, after->pose};
  const Sample& b = *after;
  const Sample& a = *(after - 1);
  const double f = (stamp_s - a.stamp_s) / (b.stamp_s - a.stamp_s);
  const double dtheta = client::normalize_angle(b.pose.theta - a.pose.theta);
  const client::Pose2 pose{a.pose.x + f * (b.pose.x - a.pose.x),
                           a.pose.y + f * (b.pose.y - a.pose.y),
                           client::normalize_angle(a.pose.theta + f * dtheta)};
  return {OdometryLookup::kReady, pose};
}

}  // namespace psoloc::bridge
