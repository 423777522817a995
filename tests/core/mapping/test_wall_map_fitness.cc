// The fitness check of `map build --walls` (core/mapping/wall_map_fitness.h) on
// simulated scans of the bundled workspace, whose true walls are known.

#include "core/mapping/wall_map_fitness.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/common/random.h"
#include "core/geometry/angle.h"
#include "core/mapping/wall_map_from_scans.h"
#include "core/sim/bundled_workspace.h"
#include "core/sim/simulation.h"

namespace psoloc {
namespace {

std::vector<PosedScan> workspace_scans(double pcl_percent) {
  SimulationConfig config;
  config.layout = single270_lidar_layout();
  config.path = bundled_m_poses();
  config.steps_between = 3;
  config.pcl_percent = pcl_percent;
  config.seed = 11;
  Result<SimulationResult> sim = run_simulation(config);
  EXPECT_TRUE(sim.ok()) << (sim.ok() ? "" : sim.error());
  std::vector<PosedScan> scans;
  for (const LogScan& s : sim->log.scans) scans.push_back({*s.true_pose, s.scan});
  return scans;
}

struct Built {
  WallMap map;
  OccupancyGrid grid;
};

Built build(const std::vector<PosedScan>& scans) {
  Result<WallMapBuild> b =
      build_wall_map_from_scans(scans, LineExtractionConfig{}, OccupancyMappingConfig{});
  EXPECT_TRUE(b.ok()) << (b.ok() ? "" : b.error());
  return {b->map, b->grid};
}

TEST(WallMapFitness, TrueWallsAreFit) {
  const std::vector<PosedScan> scans = workspace_scans(1.0);
  const Built b = build(scans);
  WallMap truth = bundled_workspace();
  truth.free_space = b.map.free_space;
  const WallMapFitness f = measure_wall_map_fitness(truth, b.grid, scans, LineExtractionConfig{});
  EXPECT_TRUE(f.fit) << describe(f);
  EXPECT_EQ(f.lost_scans, 0U);
  EXPECT_EQ(f.wall_pinned, f.scans);
  EXPECT_EQ(f.poses_in_free_space, f.poses);
  EXPECT_GT(f.wall_explained, 0.95) << describe(f);
  EXPECT_NE(describe(f).find("fit for localization"), std::string::npos);
}

TEST(WallMapFitness, NoiseEstimateFollowsTheRangeNoiseNotTheInlierBand) {
  const std::vector<PosedScan> quiet = workspace_scans(0.5);
  const std::vector<PosedScan> noisy = workspace_scans(3.0);
  WallMap truth = bundled_workspace();
  truth.free_space = build(quiet).map.free_space;
  const OccupancyGrid grid = build(quiet).grid;
  LineExtractionConfig narrow, wide;
  narrow.inlier_distance_m = 0.005;
  wide.inlier_distance_m = 0.2;
  const double quiet_narrow = measure_wall_map_fitness(truth, grid, quiet, narrow).noise_m;
  const double quiet_wide = measure_wall_map_fitness(truth, grid, quiet, wide).noise_m;
  const double noisy_wide = measure_wall_map_fitness(truth, grid, noisy, wide).noise_m;
  EXPECT_GT(quiet_narrow, 0.0);
  // The same data, bands 40x apart: the same sigma within 20 %.
  EXPECT_NEAR(quiet_narrow / quiet_wide, 1.0, 0.2) << quiet_narrow << " vs " << quiet_wide;
  // Six times the range noise: a clearly larger sigma.
  EXPECT_GT(noisy_wide, 3.0 * quiet_wide) << noisy_wide << " vs " << quiet_wide;
}

TEST(WallMapFitness, MissingWallsAreUnfitAndSayWhere) {
  const std::vector<PosedScan> scans = workspace_scans(1.0);
  const Built b = build(scans);
  // Keep only the two longest walls: most scans see mainly walls the map lacks.
  std::vector<Segment> walls = b.map.walls();
  std::sort(walls.begin(), walls.end(),
            [](const Segment& x, const Segment& y) { return x.length() > y.length(); });
  WallMap sparse;
  sparse.segments = {walls[0], walls[1]};
  sparse.free_space = b.map.free_space;
  const WallMapFitness f = measure_wall_map_fitness(sparse, b.grid, scans, LineExtractionConfig{});
  EXPECT_FALSE(f.fit);
  EXPECT_GT(f.lost_scans, 0U);
  EXPECT_LT(f.wall_explained, f.grid_explained);
  EXPECT_NE(f.reason.find("not explained by the walls"), std::string::npos) << f.reason;
  EXPECT_NE(describe(f).find("UNFIT"), std::string::npos);
}

TEST(WallMapFitness, SegmentsEverywhereCannotTellPosesApartAndAreUnfit) {
  const std::vector<PosedScan> scans = workspace_scans(1.0);
  const Built b = build(scans);
  // The true walls plus short random segments all over the room: the scans are
  // explained at their true poses and almost as well anywhere else.
  WallMap cluttered = bundled_workspace();
  cluttered.free_space = b.map.free_space;
  Rng rng(2);
  const auto [lo, hi] = cluttered.bounds();
  for (int i = 0; i < 600; ++i) {
    const double y = rng.uniform(lo.y(), hi.y());
    const Eigen::Vector2d a(rng.uniform(lo.x(), hi.x()), y);
    const double heading = rng.uniform(-kPi, kPi);
    cluttered.segments.push_back(
        {a, a + 0.3 * Eigen::Vector2d(std::cos(heading), std::sin(heading))});
  }
  const WallMapFitness f =
      measure_wall_map_fitness(cluttered, b.grid, scans, LineExtractionConfig{});
  EXPECT_FALSE(f.fit) << describe(f);
  EXPECT_EQ(f.lost_scans, 0U);
  EXPECT_GT(f.wall_chance, f.grid_chance);
  EXPECT_NE(f.reason.find("tell a right pose from a wrong one"), std::string::npos) << f.reason;
  // The true walls alone tell them apart.
  WallMap truth = bundled_workspace();
  truth.free_space = b.map.free_space;
  const WallMapFitness t = measure_wall_map_fitness(truth, b.grid, scans, LineExtractionConfig{});
  EXPECT_LT(t.wall_chance, f.wall_chance);
}

TEST(WallMapFitness, PosesOutsideTheFreeSpaceAreUnfit) {
  const std::vector<PosedScan> scans = workspace_scans(1.0);
  const Built b = build(scans);
  // A free space of one cell in a corner: the walls are right, the robot is nowhere.
  OccupancyGrid one_cell = b.grid;
  std::fill(one_cell.cells.begin(), one_cell.cells.end(), OccupancyGrid::kUnknown);
  one_cell.cells.front() = OccupancyGrid::kFree;
  WallMap map = b.map;
  map.free_space = std::move(one_cell);
  const WallMapFitness f = measure_wall_map_fitness(map, b.grid, scans, LineExtractionConfig{});
  EXPECT_FALSE(f.fit);
  EXPECT_EQ(f.lost_scans, 0U);
  EXPECT_EQ(f.poses_in_free_space, 0U);
  EXPECT_NE(f.reason.find("outside the wall map's free space"), std::string::npos) << f.reason;
}

TEST(WallMapFitness, ScansWithoutReturnsAreUnfit) {
  std::vector<PosedScan> scans = workspace_scans(1.0);
  const Built b = build(scans);
  for (PosedScan& s : scans) {
    for (Laser& laser : s.scan.lasers) {
      std::fill(laser.ranges_m.begin(), laser.ranges_m.end(),
                static_cast<float>(laser.range_max_m));
    }
  }
  const WallMapFitness f = measure_wall_map_fitness(b.map, b.grid, scans, LineExtractionConfig{});
  EXPECT_FALSE(f.fit);
  EXPECT_EQ(f.endpoints, 0U);
}

}  // namespace
}  // namespace psoloc
