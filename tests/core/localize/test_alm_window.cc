#include "core/localize/alm_window.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/geometry/angle.h"

namespace psoloc {
namespace {

// A track that turns `slip_deg` less than the odometry on every scan.
AlmCheckResult slipping_turn(int window_scans, int scans, double slip_deg) {
  AlmConfig config;
  AlmWindow window(window_scans);
  Pose2 track(1.0, 2.0, 0.3);
  const Pose2 odometry(0.1, 0.0, deg_to_rad(20.0));
  window.push(track);
  AlmCheckResult last{true, 0.0, 0.0};
  for (int i = 0; i < scans; ++i) {
    window.move(odometry);
    const Pose2 next = track * Pose2(0.1, 0.0, deg_to_rad(20.0 - slip_deg));
    // Each step passes the one-step check.
    EXPECT_TRUE(check_motion(track, next, odometry, config).passed);
    last = window.check(next, config);
    track = next;
    window.push(track);
  }
  return last;
}

TEST(AlmWindow, CatchesASlipThatEveryOneStepCheckPasses) {
  // 10 deg a scan, under the 15 deg margin: over 5 scans 50 deg against a bound of
  // 15 * sqrt(5) = 33.5 deg.
  const AlmCheckResult r = slipping_turn(5, 5, 10.0);
  EXPECT_FALSE(r.passed);
  EXPECT_NEAR(rad_to_deg(r.rotation_error_rad), 50.0, 1e-6);
}

TEST(AlmWindow, PassesDisagreementsOfRandomWalkSize) {
  // Alternating +-10 deg disagreements do not add up: the window passes them.
  AlmConfig config;
  AlmWindow window(5);
  Pose2 track(0.0, 0.0, 0.0);
  window.push(track);
  for (int i = 0; i < 12; ++i) {
    const Pose2 odometry(0.2, 0.0, deg_to_rad(15.0));
    window.move(odometry);
    const double slip = (i % 2 == 0 ? 10.0 : -10.0);
    const Pose2 next = track * Pose2(0.2, 0.0, deg_to_rad(15.0 + slip));
    EXPECT_TRUE(window.check(next, config).passed) << "scan " << i;
    track = next;
    window.push(track);
  }
}

TEST(AlmWindow, StalledOdometryThenACatchUp) {
  // The odometry reports no motion for 4 scans while the track follows the scans
  // (8 deg a scan), then the whole motion at once, which the track takes as well:
  // every one-step check passes, the window does not.
  AlmConfig config;
  AlmWindow window(5);
  Pose2 track(0.0, 0.0, 0.0);
  window.push(track);
  for (int i = 0; i < 4; ++i) {
    window.move(Pose2());
    const Pose2 next = track * Pose2(0.1, 0.0, deg_to_rad(8.0));
    EXPECT_TRUE(check_motion(track, next, Pose2(), config).passed);
    track = next;
    window.push(track);
  }
  const Pose2 catch_up(0.4, 0.1, deg_to_rad(40.0));
  window.move(catch_up);
  const Pose2 next = track * catch_up;
  EXPECT_TRUE(check_motion(track, next, catch_up, config).passed);
  EXPECT_FALSE(window.check(next, config).passed);
}

TEST(AlmWindow, OffWithZeroScansAndEmptyPasses) {
  AlmConfig config;
  AlmWindow off(0);
  off.push(Pose2(0.0, 0.0, 0.0));
  off.move(Pose2(1.0, 0.0, 0.0));
  EXPECT_EQ(off.size(), 0u);
  EXPECT_TRUE(off.check(Pose2(5.0, 5.0, 3.0), config).passed);
}

TEST(AlmWindow, KeepsAtMostItsScans) {
  AlmWindow window(3);
  for (int i = 0; i < 10; ++i) {
    window.move(Pose2(0.1, 0.0, 0.0));
    window.push(Pose2(0.1 * i, 0.0, 0.0));
  }
  EXPECT_EQ(window.size(), 3u);
}

}  // namespace
}  // namespace psoloc
