#include "core/sim/simulation.h"

#include <gtest/gtest.h>

#include "core/io/carmen_writer.h"
#include "core/sim/lidar_simulator.h"
#include "tests/support/pose_matchers.h"

namespace psoloc {
namespace {

using ::psoloc::testing::PoseNear;

SimulationConfig noisy_config(uint64_t seed) {
  SimulationConfig config;
  config.pcl_percent = 5.0;
  config.pcc_percent = 5.0;
  config.odometry.slip = true;
  config.odometry.drift = true;
  config.obstacle = ObstacleKind::kMedium;
  config.obstacle_distance_m = 1.5;
  config.steps_between = 2;
  config.seed = seed;
  return config;
}

std::string log_text(const SimulationConfig& config) {
  const Result<SimulationResult> sim = run_simulation(config);
  EXPECT_TRUE(sim.ok()) << sim.error();
  if (!sim.ok()) return {};
  const Result<std::string> text = format_carmen_log(sim->log);
  EXPECT_TRUE(text.ok()) << text.error();
  return text.ok() ? *text : std::string();
}

TEST(Simulation, SameSeedGivesByteIdenticalLog) {
  const std::string a = log_text(noisy_config(7));
  EXPECT_FALSE(a.empty());
  EXPECT_EQ(a, log_text(noisy_config(7)));
  EXPECT_NE(a, log_text(noisy_config(8)));
}

TEST(Simulation, DefaultIsTheSevenMPosesWithoutNoise) {
  const Result<SimulationResult> sim = run_simulation(SimulationConfig{});
  ASSERT_TRUE(sim.ok()) << sim.error();
  const std::vector<Pose2> path = bundled_m_poses();
  ASSERT_EQ(sim->log.scans.size(), path.size());
  EXPECT_EQ(sim->log.odometry_records, path.size());
  EXPECT_EQ(sim->perturbed_workspace.polygons, bundled_workspace().polygons);
  const RayWorld world = RayWorld::from_walls(bundled_workspace());
  for (size_t i = 0; i < path.size(); ++i) {
    const LogScan& s = sim->log.scans[i];
    EXPECT_EQ(s.index, i);
    EXPECT_EQ(sim->path_steps[i], i);
    ASSERT_TRUE(s.true_pose.has_value());
    EXPECT_EQ(*s.true_pose, path[i]);
    EXPECT_THAT(s.odometry, PoseNear(path[i], 1e-9, 1e-9));  // perfect odometry
    EXPECT_DOUBLE_EQ(s.timestamp_s, static_cast<double>(i));
    ASSERT_EQ(s.scan.lasers.size(), 3u);
    const Scan expected = simulate_scan(world, path[i], pepper_lidar_layout(), s.timestamp_s);
    for (size_t l = 0; l < 3; ++l)
      EXPECT_EQ(s.scan.lasers[l].ranges_m, expected.lasers[l].ranges_m);
  }
}

TEST(Simulation, StepsBetweenInterpolates) {
  SimulationConfig config;
  config.path = {Pose2(1, 1, 0), Pose2(2, 1, kPi / 2)};
  config.steps_between = 3;
  const Result<SimulationResult> sim = run_simulation(config);
  ASSERT_TRUE(sim.ok()) << sim.error();
  ASSERT_EQ(sim->log.scans.size(), 5u);
  EXPECT_EQ(sim->path_steps, (std::vector<size_t>{0, 4}));
  EXPECT_THAT(*sim->log.scans[2].true_pose, PoseNear(Pose2(1.5, 1, kPi / 4), 1e-12, 1e-12));
}

TEST(Simulation, PerturbationsChangeScansAndOdometry) {
  SimulationConfig config = noisy_config(3);
  config.obstacle = ObstacleKind::kNone;
  config.steps_between = 0;
  const Result<SimulationResult> sim = run_simulation(config);
  ASSERT_TRUE(sim.ok()) << sim.error();
  EXPECT_NE(sim->perturbed_workspace.polygons, bundled_workspace().polygons);
  const RayWorld clean = RayWorld::from_walls(bundled_workspace());
  const std::vector<Pose2> path = bundled_m_poses();
  size_t differing = 0;
  for (size_t i = 0; i < path.size(); ++i) {
    const Scan expected = simulate_scan(clean, path[i], config.layout);
    for (size_t l = 0; l < 3; ++l) {
      differing += sim->log.scans[i].scan.lasers[l].ranges_m != expected.lasers[l].ranges_m;
    }
  }
  EXPECT_EQ(differing, 21u);
  EXPECT_THAT(sim->log.scans[0].odometry, PoseNear(path[0], 1e-12, 1e-12));  // reset at M1
  const Pose2& last = sim->log.scans.back().odometry;
  EXPECT_GT((last.translation() - path.back().translation()).norm(), 1e-3);
}

TEST(Simulation, ObstacleShortensTheFrontBeams) {
  SimulationConfig config;
  config.path = {bundled_m_poses()[0]};  // M1 faces +x with 3 m of room ahead
  config.obstacle = ObstacleKind::kMajor;
  config.obstacle_distance_m = 0.5;
  const Result<SimulationResult> sim = run_simulation(config);
  ASSERT_TRUE(sim.ok()) << sim.error();
  const Laser& front = sim->log.scans[0].scan.lasers[0];
  // The front laser sits 0.06 m ahead of the centre: the central beam reads 0.44 m.
  EXPECT_NEAR(front.ranges_m[7], 0.44, 1e-5);
}

TEST(Simulation, NoiseStreamsAreIndependent) {
  // Turning obstacles on must not change the corner perturbation of the same seed.
  SimulationConfig a = noisy_config(5);
  SimulationConfig b = a;
  b.obstacle = ObstacleKind::kNone;
  const Result<SimulationResult> ra = run_simulation(a);
  const Result<SimulationResult> rb = run_simulation(b);
  ASSERT_TRUE(ra.ok() && rb.ok());
  EXPECT_EQ(ra->perturbed_workspace.polygons, rb->perturbed_workspace.polygons);
  EXPECT_EQ(ra->log.scans.back().odometry, rb->log.scans.back().odometry);
}

TEST(Simulation, RejectsBadConfigNamingTheField) {
  struct Case {
    SimulationConfig config;
    std::string field;
  };
  std::vector<Case> cases(6);
  cases[0].config.path.clear();
  cases[0].field = "path";
  cases[1].config.steps_between = -1;
  cases[1].field = "steps_between";
  cases[2].config.pcl_percent = -1.0;
  cases[2].field = "pcl_percent";
  cases[3].config.pcc_percent = 100.0;
  cases[3].field = "pcc_percent";
  cases[4].config.obstacle = ObstacleKind::kMinor;
  cases[4].config.obstacle_distance_m = 0.0;
  cases[4].field = "obstacle_distance_m";
  cases[5].config.layout.lasers[0].beam_count = 0;
  cases[5].field = "beam_count";
  for (const Case& c : cases) {
    const Result<SimulationResult> sim = run_simulation(c.config);
    ASSERT_FALSE(sim.ok()) << c.field;
    EXPECT_NE(sim.error().find(c.field), std::string::npos) << sim.error();
  }
}

}  // namespace
}  // namespace psoloc
