#pragma once

// OdometryTracker: the odometry delta to send with each scan, from the odometry
// pose at that scan's stamp: the motion since the last scan the session accepted,
// in the robot frame at that scan (what Session::send() takes). A scan that is
// refused (bad message) or skipped is never committed, so its motion is part of
// the next delta and nothing is lost.

#include <optional>

#include "psoloc/client/types.h"

namespace psoloc::bridge {

class OdometryTracker {
 public:
  // The delta from the last committed pose to `odom_at_scan`; identity when none.
  client::OdometryDelta delta_to(const client::Pose2& odom_at_scan) const;
  // The scan at `odom_at_scan` was accepted: later deltas start there.
  void commit(const client::Pose2& odom_at_scan) { previous_ = odom_at_scan; }
  // Forget the last pose (the next delta is identity), e.g. for a new session.
  void reset() { previous_.reset(); }

 private:
  std::optional<client::Pose2> previous_;
};

}  // namespace psoloc::bridge
