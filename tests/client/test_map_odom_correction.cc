#include "psoloc/client/map_odom_correction.h"

#include <gtest/gtest.h>

#include <cmath>

#include "psoloc/client/se2.h"

namespace psoloc::client {
namespace {

PoseEstimate estimate(uint64_t sequence, LocalizationStatus status, const Pose2& pose) {
  PoseEstimate e;
  e.sequence = sequence;
  e.timestamp_s = static_cast<double>(sequence);
  e.status = status;
  e.has_pose = true;
  e.pose = pose;
  return e;
}

void expect_near(const Pose2& a, const Pose2& b) {
  EXPECT_NEAR(a.x, b.x, 1e-12);
  EXPECT_NEAR(a.y, b.y, 1e-12);
  EXPECT_NEAR(normalize_angle(a.theta - b.theta), 0.0, 1e-12);
}

TEST(MapOdomCorrection, ComposedWithTheScansOdometryGivesTheVerifiedPose) {
  MapOdomCorrection correction;
  const Pose2 odom{3.0, -1.0, 2.5};
  const Pose2 verified{10.0, 4.0, -0.7};
  correction.remember(1, odom);
  ASSERT_TRUE(correction.on_estimate(estimate(1, LocalizationStatus::kLocalized, verified)));
  ASSERT_TRUE(correction.current().has_value());
  expect_near(*correction.map_pose(odom), verified);  // map->odom * odom->base = map->base
  // Later odometry moves the map pose by the same motion in the robot frame.
  const Pose2 step{0.5, 0.1, 0.2};
  expect_near(*correction.map_pose(compose(odom, step)), compose(verified, step));
  EXPECT_EQ(correction.current()->sequence, 1u);
}

TEST(MapOdomCorrection, IsHeldThroughUnverifiedLostAndAmbiguousEstimates) {
  MapOdomCorrection correction;
  correction.remember(1, {0.0, 0.0, 0.0});
  ASSERT_TRUE(correction.on_estimate(estimate(1, LocalizationStatus::kLocalized, {1.0, 2.0, 0.0})));
  for (const LocalizationStatus s :
       {LocalizationStatus::kUnverified, LocalizationStatus::kLost, LocalizationStatus::kAmbiguous,
        LocalizationStatus::kNeedMoreData}) {
    const uint64_t sequence = correction.current()->sequence + 1 + static_cast<uint64_t>(s);
    correction.remember(sequence, {5.0, 5.0, 1.0});
    EXPECT_FALSE(correction.on_estimate(estimate(sequence, s, {9.0, 9.0, 0.0})));
  }
  expect_near(correction.current()->map_from_odom, {1.0, 2.0, 0.0});
  correction.forget();
  EXPECT_FALSE(correction.current().has_value());
  EXPECT_FALSE(correction.map_pose({0.0, 0.0, 0.0}).has_value());
}

TEST(MapOdomCorrection, UsesTheOdometryOfTheAnsweredScanWhenTheServerCoalesced) {
  MapOdomCorrection correction;
  correction.remember(1, {1.0, 0.0, 0.0});
  correction.remember(2, {2.0, 0.0, 0.0});
  correction.remember(3, {3.0, 0.0, 0.0});
  // Scans 1 and 2 were coalesced into 3: its estimate pairs with odometry 3.
  ASSERT_TRUE(
      correction.on_estimate(estimate(3, LocalizationStatus::kLocalized, {13.0, 0.0, 0.0})));
  expect_near(correction.current()->map_from_odom, {10.0, 0.0, 0.0});
  // An estimate of a scan it never saw changes nothing.
  EXPECT_FALSE(
      correction.on_estimate(estimate(9, LocalizationStatus::kLocalized, {0.0, 0.0, 0.0})));
  expect_near(correction.current()->map_from_odom, {10.0, 0.0, 0.0});
}

TEST(MapOdomCorrection, ANewSessionsSequencesStartOver) {
  MapOdomCorrection correction;
  correction.remember(5, {1.0, 0.0, 0.0});
  correction.remember(1, {4.0, 0.0, 0.0});  // sequence restarted
  ASSERT_TRUE(correction.on_estimate(estimate(1, LocalizationStatus::kLocalized, {5.0, 0.0, 0.0})));
  expect_near(correction.current()->map_from_odom, {1.0, 0.0, 0.0});
}

}  // namespace
}  // namespace psoloc::client
