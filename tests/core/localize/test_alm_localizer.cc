#include "core/localize/alm_localizer.h"

#include <gtest/gtest.h>

#include "core/localize/alm_check.h"
#include "core/localize/make_localizer.h"
#include "core/sim/lidar_simulator.h"
#include "core/sim/simulation.h"
#include "tests/support/pose_matchers.h"

namespace psoloc {
namespace {

using testing::PoseNear;

std::unique_ptr<Localizer> localizer_for(const LocalizerConfig& config) {
  auto localizer = make_localizer(bundled_workspace(), config);
  EXPECT_TRUE(localizer.ok()) << localizer.error();
  return std::move(localizer).value();
}

CarmenLog simulated_path(uint64_t seed, double pcl_percent = 1.0) {
  SimulationConfig sim;
  sim.pcl_percent = pcl_percent;
  sim.seed = seed;
  auto result = run_simulation(sim);
  EXPECT_TRUE(result.ok()) << result.error();
  return result->log;
}

Scan scan_at(const Pose2& pose) {
  return simulate_scan(RayWorld::from_walls(bundled_workspace()), pose, pepper_lidar_layout());
}

TEST(AlmLocalizer, FirstScanWaitsThenThePairIsVerifiedWithAnAnchor) {
  auto localizer = localizer_for(room_preset());
  const CarmenLog log = simulated_path(3);
  const auto deltas = odometry_deltas(log);
  const LocalizationResult first = localizer->process(log.scans[0].scan, deltas[0]);
  EXPECT_EQ(first.status, LocalizationStatus::kNeedMoreData);
  EXPECT_FALSE(first.has_pose);
  const LocalizationResult second = localizer->process(log.scans[1].scan, deltas[1]);
  ASSERT_EQ(second.status, LocalizationStatus::kLocalized);
  EXPECT_THAT(second.pose, PoseNear(*log.scans[1].true_pose, 0.05, deg_to_rad(3)));
  ASSERT_TRUE(second.anchor.has_value());
  EXPECT_DOUBLE_EQ(second.anchor->timestamp_s, log.scans[0].timestamp_s);
  EXPECT_THAT(second.anchor->pose, PoseNear(*log.scans[0].true_pose, 0.05, deg_to_rad(3)));
  EXPECT_GT(second.evaluations, 0);
}

TEST(AlmLocalizer, AnAnchorAfterAFailedFirstPairCarriesItsOwnScansTimestamp) {
  // Regression: when the first pair fails its check and a later pair is verified,
  // the anchor is the later pair's first scan and must carry that scan's timestamp
  // (it was reported with scan 0's, which put scan 1's pose at scan 0's time).
  LocalizerConfig config = room_preset();
  config.alm.max_repeats = 2;
  auto localizer = localizer_for(config);
  const CarmenLog log = simulated_path(3);
  ASSERT_GE(log.scans.size(), 3U);
  std::vector<Pose2> deltas = odometry_deltas(log);
  // A corrupted odometry delta between scans 0 and 1: no pair can agree with it.
  deltas[1] = deltas[1] * Pose2(0.0, 0.8, deg_to_rad(60));
  EXPECT_EQ(localizer->process(log.scans[0].scan, deltas[0]).status,
            LocalizationStatus::kNeedMoreData);
  const LocalizationResult failed = localizer->process(log.scans[1].scan, deltas[1]);
  ASSERT_EQ(failed.status, LocalizationStatus::kUnverified);
  EXPECT_FALSE(failed.anchor.has_value());
  const LocalizationResult verified = localizer->process(log.scans[2].scan, deltas[2]);
  ASSERT_EQ(verified.status, LocalizationStatus::kLocalized);
  ASSERT_TRUE(verified.anchor.has_value());
  EXPECT_DOUBLE_EQ(verified.anchor->timestamp_s, log.scans[1].timestamp_s);
  EXPECT_NE(verified.anchor->timestamp_s, log.scans[0].timestamp_s);
  EXPECT_THAT(verified.anchor->pose, PoseNear(*log.scans[1].true_pose, 0.05, deg_to_rad(3)));
}

TEST(AlmLocalizer, TracksTheWholePathWithAlgorithm5) {
  auto localizer = localizer_for(room_preset());
  const CarmenLog log = simulated_path(4);
  const auto deltas = odometry_deltas(log);
  for (size_t i = 0; i < log.scans.size(); ++i) {
    const LocalizationResult r = localizer->process(log.scans[i].scan, deltas[i]);
    if (i == 0) continue;
    ASSERT_EQ(r.status, LocalizationStatus::kLocalized) << "scan " << i;
    EXPECT_THAT(r.pose, PoseNear(*log.scans[i].true_pose, 0.05, deg_to_rad(3))) << "scan " << i;
  }
}

TEST(AlmLocalizer, RejectsAPairThatDisagreesWithTheOdometry) {
  LocalizerConfig config = room_preset();
  config.alm.max_repeats = 3;
  auto localizer = localizer_for(config);
  const Pose2 a = bundled_m_poses()[0];
  const Pose2 b = bundled_m_poses()[1];
  // The odometry claims a motion the scans cannot both agree with.
  const Pose2 wrong = Pose2::between(a, b) * Pose2(0.0, 0.6, deg_to_rad(40));
  localizer->process(scan_at(a), Pose2());
  const LocalizationResult r = localizer->process(scan_at(b), wrong);
  EXPECT_EQ(r.status, LocalizationStatus::kUnverified);
  EXPECT_TRUE(r.has_pose);
  EXPECT_EQ(r.repeats, 3);
}

TEST(AlmLocalizer, TheTrapTwinFailsTheCheckAgainstTheTruth) {
  // What ALM relies on: the local optimum of P1 does not move consistently with a
  // true neighbour pose.
  const Pose2 p1 = bundled_trap_pose();
  const Pose2 twin = bundled_trap_twin_pose();
  const Pose2 step(0.3, 0.0, deg_to_rad(10));
  const Pose2 next = p1 * step;
  EXPECT_TRUE(check_motion(p1, next, step, AlmConfig{}).passed);
  EXPECT_FALSE(check_motion(twin, next, step, AlmConfig{}).passed);
}

TEST(AlmLocalizer, WaitsForEnoughMotionBeforeFormingAPair) {
  auto localizer = localizer_for(room_preset());
  const Pose2 a = bundled_m_poses()[0];
  localizer->process(scan_at(a), Pose2());
  const Pose2 tiny(0.02, 0.0, 0.01);
  const LocalizationResult r = localizer->process(scan_at(a * tiny), tiny);
  EXPECT_EQ(r.status, LocalizationStatus::kNeedMoreData);
  EXPECT_EQ(r.evaluations, 0);
}

TEST(AlmLocalizer, KidnappedRobotGoesLostThenRecovers) {
  LocalizerConfig config = room_preset();
  config.alm.max_repeats = 2;
  config.alm.lost_after_unverified = 2;
  auto localizer = localizer_for(config);
  const std::vector<Pose2> path = bundled_m_poses();
  localizer->process(scan_at(path[0]), Pose2());
  ASSERT_EQ(localizer->process(scan_at(path[1]), Pose2::between(path[0], path[1])).status,
            LocalizationStatus::kLocalized);
  // Carried to M5 with no odometry: the check fails until the session is LOST.
  const Pose2 still;
  EXPECT_EQ(localizer->process(scan_at(path[4]), still).status, LocalizationStatus::kUnverified);
  EXPECT_EQ(localizer->process(scan_at(path[4]), still).status, LocalizationStatus::kLost);
  // Re-initialization with Algorithm 4 from the new place.
  localizer->process(scan_at(path[4]), still);
  const LocalizationResult r =
      localizer->process(scan_at(path[5]), Pose2::between(path[4], path[5]));
  ASSERT_EQ(r.status, LocalizationStatus::kLocalized);
  EXPECT_THAT(r.pose, PoseNear(path[5], 0.05, deg_to_rad(3)));
}

TEST(AlmLocalizer, SameSeedSameResultDifferentSeedDifferentSearch) {
  const CarmenLog log = simulated_path(5, 5.0);
  const auto deltas = odometry_deltas(log);
  auto run = [&](uint64_t seed) {
    LocalizerConfig config = room_preset();
    config.seed = seed;
    auto localizer = localizer_for(config);
    std::vector<LocalizationResult> results;
    for (size_t i = 0; i < log.scans.size(); ++i) {
      results.push_back(localizer->process(log.scans[i].scan, deltas[i]));
    }
    return results;
  };
  const auto a = run(11), b = run(11), c = run(12);
  bool differs = false;
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].pose, b[i].pose);
    EXPECT_EQ(a[i].evaluations, b[i].evaluations);
    EXPECT_EQ(a[i].status, b[i].status);
    differs |= !(a[i].pose == c[i].pose);
  }
  EXPECT_TRUE(differs);
}

TEST(AlmLocalizer, WithoutAlmEveryScanGetsOnePlainRun) {
  LocalizerConfig config = room_preset();
  config.alm.enabled = false;
  config.optimizer.stopping.stall_iterations = 0;  // all Ni iterations, to count them
  auto localizer = localizer_for(config);
  const LocalizationResult r = localizer->process(scan_at(bundled_m_poses()[2]), Pose2());
  EXPECT_EQ(r.status, LocalizationStatus::kLocalized);
  EXPECT_EQ(r.repeats, 0);
  EXPECT_GE(r.evaluations, 70 * 100);
}

TEST(OdometryLocalizer, DeadReckonsFromTheInitialPose) {
  LocalizerConfig config = room_preset();
  config.optimizer.kind = OptimizerKind::kOdometry;
  config.initial_pose = Pose2(1.0, 1.0, 0.0);
  auto localizer = localizer_for(config);
  const Scan scan = scan_at(config.initial_pose);
  EXPECT_THAT(localizer->process(scan, Pose2(5, 5, 1)).pose, PoseNear(config.initial_pose, 0, 0));
  const LocalizationResult r = localizer->process(scan, Pose2(0.5, 0.0, kPi / 2));
  EXPECT_THAT(r.pose, PoseNear(Pose2(1.5, 1.0, kPi / 2), 1e-12, 1e-12));
}

TEST(MakeLocalizer, RejectsBadConfigAndBadMapWithTheField) {
  LocalizerConfig config = room_preset();
  config.optimizer.pso.population = 0;
  auto bad = make_localizer(bundled_workspace(), config);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().find("optimizer.pso.population is 0"), std::string::npos);
  auto empty = make_localizer(WallMap{}, room_preset());
  ASSERT_FALSE(empty.ok());
  EXPECT_EQ(empty.error().rfind("map: ", 0), 0u);
}

}  // namespace
}  // namespace psoloc
