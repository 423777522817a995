#include "ros/bridge/odometry_tracker.h"

#include "psoloc/client/se2.h"

namespace psoloc::bridge {

client::OdometryDelta OdometryTracker::delta_to(const client::Pose2& odom_at_scan) const {
  if (!previous_) return {};
  return client::to_delta(client::between(*previous_, odom_at_scan));
}

}  // namespace psoloc::bridge
