#include "psoloc/client/map_odom_correction.h"

#include <algorithm>

#include "psoloc/client/se2.h"

namespace psoloc::client {

MapOdomCorrection::MapOdomCorrection(size_t max_pending)
    : max_pending_(std::max<size_t>(max_pending, 1)) {}

void MapOdomCorrection::remember(uint64_t sequence, const Pose2& odom_at_scan) {
  if (!pending_.empty() && sequence <= pending_.back().sequence) {
    // A new session restarts the sequences: what was pending will not be answered.
    pending_.clear();
  }
  pending_.push_back({sequence, odom_at_scan});
  while (pending_.size() > max_pending_) pending_.pop_front();
}

bool MapOdomCorrection::on_estimate(const PoseEstimate& estimate) {
  // Estimates come in sequence order; older pending scans were coalesced by the server.
  while (!pending_.empty() && pending_.front().sequence < estimate.sequence) pending_.pop_front();
  if (pending_.empty() || pending_.front().sequence != estimate.sequence) return false;
  const Pose2 odom = pending_.front().odom;
  pending_.pop_front();
  if (estimate.status != LocalizationStatus::kLocalized || !estimate.has_pose) return false;
  current_ =
      Correction{compose(estimate.pose, inverse(odom)), estimate.timestamp_s, estimate.sequence};
  return true;
}

void MapOdomCorrection::forget(uint64_t through_sequence) {
  current_.reset();
  while (!pending_.empty() && pending_.front().sequence <= through_sequence) pending_.pop_front();
}

std::optional<Pose2> MapOdomCorrection::map_pose(const Pose2& odom_pose) const {
  if (!current_) return std::nullopt;
  return compose(current_->map_from_odom, odom_pose);
}

}  // namespace psoloc::client
