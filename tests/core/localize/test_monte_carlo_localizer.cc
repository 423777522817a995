#include "core/localize/monte_carlo_localizer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/localize/kld_sampling.h"
#include "core/localize/make_localizer.h"
#include "core/localize/odometry_motion_model.h"
#include "core/sim/bundled_workspace.h"
#include "core/sim/simulation.h"
#include "tests/support/pose_matchers.h"

namespace psoloc {
namespace {

using ::psoloc::testing::PoseNear;

SimulationResult simulate() {
  SimulationConfig config;
  config.layout = single270_lidar_layout();
  config.steps_between = 6;
  config.pcl_percent = 1.0;
  config.seed = 3;
  Result<SimulationResult> sim = run_simulation(config);
  EXPECT_TRUE(sim.ok()) << (sim.ok() ? "" : sim.error());
  return std::move(sim).value();
}

LocalizerConfig mcl_config() {
  LocalizerConfig config = room_preset();
  config.optimizer.kind = OptimizerKind::kMcl;
  config.seed = 11;
  // The simulated odometry is exact, so the motion noise is set near its true value:
  // nav2's alphas of 0.2 diffuse the particles faster than amcl's flat likelihood
  // field (weight 10 at the true pose, 6 at 1 m off in this 4 x 3.2 m room) can
  // concentrate them within one pass of the path.
  config.mcl.odometry_noise = {0.02, 0.02, 0.02, 0.02};
  return config;
}

std::vector<LocalizationResult> run(Localizer& localizer, const CarmenLog& log) {
  const std::vector<Pose2> deltas = odometry_deltas(log);
  std::vector<LocalizationResult> results;
  for (size_t i = 0; i < log.scans.size(); ++i) {
    results.push_back(localizer.process(log.scans[i].scan, deltas[i]));
  }
  return results;
}

TEST(MonteCarloLocalizer, GloballyLocalizesInTheBundledWorkspace) {
  const SimulationResult sim = simulate();
  Result<std::unique_ptr<Localizer>> localizer =
      make_localizer(Map(bundled_workspace()), mcl_config());
  ASSERT_TRUE(localizer.ok()) << localizer.error();
  const std::vector<LocalizationResult> results = run(**localizer, sim.log);
  EXPECT_EQ(results.front().status, LocalizationStatus::kNeedMoreData);
  EXPECT_FALSE(results.front().has_pose);
  // Converged by the end of the path, and on the right pose.
  const size_t last = results.size() - 1;
  EXPECT_EQ(results[last].status, LocalizationStatus::kLocalized);
  EXPECT_THAT(results[last].pose, PoseNear(*sim.log.scans[last].true_pose, 0.1, deg_to_rad(5.0)));
  int localized = 0;
  for (size_t i = 0; i < results.size(); ++i) {
    if (results[i].status != LocalizationStatus::kLocalized) continue;
    ++localized;
    EXPECT_THAT(results[i].pose, PoseNear(*sim.log.scans[i].true_pose, 0.15, deg_to_rad(8.0)))
        << "scan " << i;
  }
  // Converges after ~16 filter updates (about 30 of the 43 scans; measured 11 localized).
  EXPECT_GE(localized, 8);
}

TEST(MonteCarloLocalizer, SameSeedSameEstimates) {
  const SimulationResult sim = simulate();
  auto a = make_localizer(Map(bundled_workspace()), mcl_config());
  auto b = make_localizer(Map(bundled_workspace()), mcl_config());
  ASSERT_TRUE(a.ok() && b.ok());
  const auto ra = run(**a, sim.log);
  const auto rb = run(**b, sim.log);
  for (size_t i = 0; i < ra.size(); ++i) EXPECT_EQ(ra[i].pose, rb[i].pose) << i;
  (*a)->reset();
  const auto rc = run(**a, sim.log);
  for (size_t i = 0; i < ra.size(); ++i) EXPECT_EQ(ra[i].pose, rc[i].pose) << i;
}

TEST(MonteCarloLocalizer, TracksFromAnInitialPose) {
  const SimulationResult sim = simulate();
  LocalizerConfig config = mcl_config();
  config.mcl.global_localization = false;
  config.initial_pose = *sim.log.scans.front().true_pose;
  auto localizer = make_localizer(Map(bundled_workspace()), config);
  ASSERT_TRUE(localizer.ok());
  const auto results = run(**localizer, sim.log);
  for (size_t i = results.size() / 4; i < results.size(); ++i) {
    ASSERT_TRUE(results[i].has_pose) << i;
    EXPECT_THAT(results[i].pose, PoseNear(*sim.log.scans[i].true_pose, 0.15, deg_to_rad(8.0)))
        << "scan " << i;
  }
}

TEST(MonteCarloLocalizer, RejectsBadMclConfig) {
  LocalizerConfig config = mcl_config();
  config.mcl.min_particles = 3000;  // above max_particles
  auto localizer = make_localizer(Map(bundled_workspace()), config);
  ASSERT_FALSE(localizer.ok());
  EXPECT_NE(localizer.error().find("mcl.max_particles"), std::string::npos);
}

TEST(KldSampling, LimitGrowsWithBinsAndIsClamped) {
  EXPECT_EQ(kld_sample_limit(1, 0.05, 0.99, 500, 2000), 500);
  EXPECT_EQ(kld_sample_limit(5, 0.05, 0.99, 500, 2000), 500);
  const int mid = kld_sample_limit(50, 0.05, 0.99, 10, 100000);
  // 49 / (2 * 0.05) * (1 - b + sqrt(b) * 0.99)^3 with b = 2 / (9 * 49): 490 * 1.19822 = 587.1
  EXPECT_EQ(mid, 588);
  EXPECT_EQ(kld_sample_limit(10000, 0.05, 0.99, 500, 2000), 2000);
}

TEST(OdometryMotionModel, NoiseFreeMotionIsExactAndNoiseIsUnbiased) {
  Rng rng(5);
  const Pose2 start(1.0, 2.0, 0.5);
  const Pose2 delta(0.4, 0.1, 0.3);
  EXPECT_THAT(sample_odometry_motion(start, delta, OdometryNoise{0, 0, 0, 0}, rng),
              PoseNear(start * delta, 1e-12, 1e-12));
  double mx = 0.0, my = 0.0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const Pose2 p = sample_odometry_motion(start, delta, OdometryNoise{}, rng);
    mx += p.x / n;
    my += p.y / n;
  }
  const Pose2 expected = start * delta;
  EXPECT_NEAR(mx, expected.x, 0.02);
  EXPECT_NEAR(my, expected.y, 0.02);
}

}  // namespace
}  // namespace psoloc
