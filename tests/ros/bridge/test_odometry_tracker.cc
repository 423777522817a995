#include "ros/bridge/odometry_tracker.h"

#include <gtest/gtest.h>

#include <cmath>

namespace psoloc::bridge {
namespace {

TEST(OdometryTracker, FirstDeltaIsIdentityThenMotionInTheEarlierRobotFrame) {
  OdometryTracker tracker;
  const client::Pose2 a{1.0, 1.0, M_PI / 2};
  const client::OdometryDelta first = tracker.delta_to(a);
  EXPECT_EQ(first.dx_m, 0.0);
  EXPECT_EQ(first.dtheta_rad, 0.0);
  tracker.commit(a);
  // One metre along the robot's heading (world +y), turning 0.1 rad.
  const client::OdometryDelta d = tracker.delta_to({1.0, 2.0, M_PI / 2 + 0.1});
  EXPECT_NEAR(d.dx_m, 1.0, 1e-12);
  EXPECT_NEAR(d.dy_m, 0.0, 1e-12);
  EXPECT_NEAR(d.dtheta_rad, 0.1, 1e-12);
}

TEST(OdometryTracker, AnUncommittedScanLeavesItsMotionToTheNextDelta) {
  OdometryTracker tracker;
  tracker.commit({0.0, 0.0, 0.0});
  (void)tracker.delta_to({1.0, 0.0, 0.0});  // refused by the session: not committed
  const client::OdometryDelta d = tracker.delta_to({2.0, 0.0, 0.0});
  EXPECT_NEAR(d.dx_m, 2.0, 1e-12);
  tracker.reset();
  EXPECT_EQ(tracker.delta_to({5.0, 0.0, 0.0}).dx_m, 0.0);
}

}  // namespace
}  // namespace psoloc::bridge
