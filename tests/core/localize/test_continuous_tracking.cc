// Continuous tracking (TrackingConfig::continuous) on the bundled workspace:
// every scan after the start gets a pose, LOCALIZED only when the ALM check against
// the last verified pose and the odometry since passes.

#include <gtest/gtest.h>

#include "core/localize/alm_localizer.h"
#include "core/localize/make_localizer.h"
#include "core/sim/bundled_workspace.h"
#include "core/sim/lidar_layout.h"
#include "core/sim/lidar_simulator.h"
#include "tests/support/pose_matchers.h"

namespace psoloc {
namespace {

using testing::PoseNear;

LocalizerConfig tracking_config(const Pose2& start) {
  LocalizerConfig config = room_preset();
  config.tracking.continuous = true;
  config.tracking.window_m = 0.3;
  config.tracking.window_rad = 0.2;
  config.tracking.prior_weight_m = 0.003;
  config.tracking.start_from_initial_pose = true;
  config.initial_pose = start;
  config.seed = 11;
  return config;
}

std::unique_ptr<Localizer> localizer_for(const LocalizerConfig& config) {
  auto localizer = make_localizer(bundled_workspace(), config);
  EXPECT_TRUE(localizer.ok()) << localizer.error();
  return std::move(localizer).value();
}

Scan scan_at(const Pose2& pose) {
  return simulate_scan(RayWorld::from_walls(bundled_workspace()), pose, pepper_lidar_layout());
}

// From M1 towards M2 in steps of about 4 cm.
std::vector<Pose2> dense_path() {
  const Pose2 a = bundled_m_poses()[0];
  const Pose2 b = bundled_m_poses()[1];
  const Pose2 motion = Pose2::between(a, b);
  const int steps = static_cast<int>(std::ceil(motion.translation_norm() / 0.04));
  std::vector<Pose2> path;
  for (int k = 0; k <= steps; ++k) {
    const double f = static_cast<double>(k) / steps;
    path.push_back(a * Pose2(f * motion.x, f * motion.y, f * motion.theta));
  }
  return path;
}

TEST(ContinuousTracking, FromAKnownStartEveryScanIsVerified) {
  const std::vector<Pose2> path = dense_path();
  ASSERT_GE(path.size(), 10u);
  auto localizer = localizer_for(tracking_config(path[0] * Pose2(0.05, -0.04, 0.03)));
  for (size_t i = 0; i < path.size(); ++i) {
    const Pose2 delta = i == 0 ? Pose2() : Pose2::between(path[i - 1], path[i]);
    const LocalizationResult r = localizer->process(scan_at(path[i]), delta);
    ASSERT_EQ(r.status, LocalizationStatus::kLocalized) << "scan " << i;
    EXPECT_THAT(r.pose, PoseNear(path[i], 0.03, deg_to_rad(2))) << "scan " << i;
  }
}

TEST(ContinuousTracking, AnOdometrySlipGivesUnverifiedPosesThenTheTrackReverifies) {
  const std::vector<Pose2> path = dense_path();
  LocalizerConfig config = tracking_config(path[0]);
  config.alm.lost_after_unverified = 2;
  auto localizer = localizer_for(config);
  const size_t slip_at = 3;
  int unverified = 0;
  bool verified_after_slip = false;
  for (size_t i = 0; i < path.size(); ++i) {
    Pose2 delta = i == 0 ? Pose2() : Pose2::between(path[i - 1], path[i]);
    // The wheels report 0.2 m sideways that never happened: the accumulated
    // odometry now disagrees with any true pose by more than the 15 cm margin.
    if (i == slip_at) delta = delta * Pose2(0.0, 0.2, 0.0);
    const LocalizationResult r = localizer->process(scan_at(path[i]), delta);
    ASSERT_TRUE(r.has_pose) << "scan " << i;
    ASSERT_NE(r.status, LocalizationStatus::kLost) << "scan " << i;
    // The scan, not the slipped odometry, decides where the track is.
    EXPECT_THAT(r.pose, PoseNear(path[i], 0.05, deg_to_rad(3))) << "scan " << i;
    if (i < slip_at) {
      EXPECT_EQ(r.status, LocalizationStatus::kLocalized) << "scan " << i;
    }
    if (i == slip_at) {
      EXPECT_EQ(r.status, LocalizationStatus::kUnverified);
    }
    if (r.status == LocalizationStatus::kUnverified) ++unverified;
    if (i > slip_at && r.status == LocalizationStatus::kLocalized) verified_after_slip = true;
  }
  // Two failed checks re-anchor on the track, then 10 cm of motion verifies it again.
  EXPECT_GE(unverified, 2);
  EXPECT_LE(unverified, 6);
  EXPECT_TRUE(verified_after_slip);
}

TEST(ContinuousTracking, AKidnappedRobotIsLostOnceTheScansStopFitting) {
  const std::vector<Pose2> path = dense_path();
  LocalizerConfig config = tracking_config(path[0]);
  config.alm.lost_after_unverified = 2;
  config.tracking.lost_fitness_m = 0.1;
  auto localizer = localizer_for(config);
  ASSERT_EQ(localizer->process(scan_at(path[0]), Pose2()).status, LocalizationStatus::kLocalized);
  // Carried to M5 with no odometry: nothing near the track explains the scan.
  const Pose2 far = bundled_m_poses()[4];
  EXPECT_EQ(localizer->process(scan_at(far), Pose2()).status, LocalizationStatus::kUnverified);
  EXPECT_EQ(localizer->process(scan_at(far), Pose2()).status, LocalizationStatus::kLost);
}

TEST(ContinuousTracking, ThePaperModeStillGoesLostAfterTheFailures) {
  // continuous off: the same slip ends the track (Algorithm 5 and kLost).
  const std::vector<Pose2> path = dense_path();
  LocalizerConfig config = tracking_config(path[0]);
  config.tracking.continuous = false;
  config.alm.lost_after_unverified = 2;
  config.alm.max_repeats = 1;
  auto localizer = localizer_for(config);
  bool lost = false;
  for (size_t i = 0; i < 8 && i < path.size(); ++i) {
    Pose2 delta = i == 0 ? Pose2() : Pose2::between(path[i - 1], path[i]);
    if (i == 3) delta = delta * Pose2(0.0, 0.2, 0.0);
    if (localizer->process(scan_at(path[i]), delta).status == LocalizationStatus::kLost) {
      lost = true;
    }
  }
  EXPECT_TRUE(lost);
}

TEST(ContinuousTracking, ResetForgetsTheTrackAndStartsFromTheInitialPoseAgain) {
  const std::vector<Pose2> path = dense_path();
  auto localizer = localizer_for(tracking_config(path[0]));
  const LocalizationResult first = localizer->process(scan_at(path[0]), Pose2());
  localizer->process(scan_at(path[1]), Pose2::between(path[0], path[1]));
  localizer->reset();
  const LocalizationResult again = localizer->process(scan_at(path[0]), Pose2());
  EXPECT_EQ(again.status, LocalizationStatus::kLocalized);
  EXPECT_EQ(again.pose, first.pose);  // same seed, same start, same pose
}

}  // namespace
}  // namespace psoloc
