#include "core/mapping/occupancy_mapping.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/sim/bundled_workspace.h"
#include "core/sim/lidar_simulator.h"
#include "core/sim/simulation.h"

namespace psoloc {
namespace {

std::vector<PosedScan> simulated_scans() {
  SimulationConfig config;
  config.layout = single270_lidar_layout();
  // The M-path never sees the right face of the box inset (x = 3.1 m, 0.35 m long);
  // two more stops beside it do.
  config.path = bundled_m_poses();
  config.path.push_back(Pose2(3.6, 0.8, 3.0));
  config.path.push_back(Pose2(3.5, 0.6, 3.1));
  config.steps_between = 4;
  Result<SimulationResult> sim = run_simulation(config);
  EXPECT_TRUE(sim.ok()) << (sim.ok() ? "" : sim.error());
  std::vector<PosedScan> scans;
  for (const LogScan& s : sim->log.scans) scans.push_back({*s.true_pose, s.scan});
  return scans;
}

TEST(OccupancyMapping, WallsOccupiedInsideFreeOutsideUnknown) {
  const std::vector<PosedScan> scans = simulated_scans();
  ASSERT_GT(scans.size(), 20U);
  OccupancyMappingConfig config;
  config.resolution_m = 0.05;
  Result<OccupancyGrid> grid = build_occupancy_grid(scans, config);
  ASSERT_TRUE(grid.ok()) << grid.error();
  ASSERT_TRUE(validate(*grid).ok());

  // Points sampled along every true wall: their cell (or a 4-neighbour, for points
  // on a cell border) is occupied.
  int on_wall = 0, occupied = 0;
  for (const Segment& wall : bundled_workspace().walls()) {
    for (double t = 0.05; t < 0.95; t += 0.05) {
      const Eigen::Vector2d p = wall.a + t * (wall.b - wall.a);
      int col = 0, row = 0;
      ASSERT_TRUE(grid->world_to_cell(p, &col, &row));
      ++on_wall;
      bool hit = false;
      for (int dc = -1; dc <= 1; ++dc) {
        for (int dr = -1; dr <= 1; ++dr) hit = hit || grid->is_occupied(col + dc, row + dr);
      }
      occupied += hit;
    }
  }
  EXPECT_GE(occupied, on_wall * 95 / 100) << occupied << " of " << on_wall;

  // The robot's own cells are free; a point outside the room was never seen.
  for (const PosedScan& s : scans) {
    int col = 0, row = 0;
    ASSERT_TRUE(grid->world_to_cell(s.pose.translation(), &col, &row));
    EXPECT_TRUE(grid->is_free(col, row));
  }
  int col = 0, row = 0;
  ASSERT_TRUE(grid->world_to_cell({-0.6, -0.6}, &col, &row));
  EXPECT_EQ(grid->at(col, row), OccupancyGrid::kUnknown);
}

TEST(OccupancyMapping, NoReturnClearsOnlyUpToTheCap) {
  Scan scan;
  Laser laser;
  laser.angle_min_rad = 0.0;
  laser.angle_increment_rad = 0.01;
  laser.range_max_m = 20.0;
  laser.ranges_m = {20.0f};  // one no-return beam along +x
  scan.lasers.push_back(laser);
  OccupancyMappingConfig config;
  config.resolution_m = 0.1;
  config.no_return_free_m = 2.0;
  Result<OccupancyMapper> mapper = OccupancyMapper::create(config, {-1.0, -1.0}, {10.0, 1.0});
  ASSERT_TRUE(mapper.ok()) << mapper.error();
  mapper->insert(scan, Pose2(0.0, 0.0, 0.0));
  const OccupancyGrid grid = mapper->grid();
  int col = 0, row = 0;
  ASSERT_TRUE(grid.world_to_cell({1.0, 0.0}, &col, &row));
  EXPECT_LT(mapper->log_odds(col, row), 0.0);
  ASSERT_TRUE(grid.world_to_cell({3.0, 0.0}, &col, &row));
  EXPECT_FALSE(mapper->observed(col, row));
  for (int8_t c : grid.cells) EXPECT_NE(c, OccupancyGrid::kOccupied);
}

TEST(OccupancyMapping, LogOddsAreClamped) {
  Scan scan;
  Laser laser;
  laser.angle_increment_rad = 0.01;
  laser.range_max_m = 20.0;
  laser.ranges_m = {2.0f};
  scan.lasers.push_back(laser);
  OccupancyMappingConfig config;
  Result<OccupancyMapper> mapper = OccupancyMapper::create(config, {-1.0, -1.0}, {3.0, 1.0});
  ASSERT_TRUE(mapper.ok());
  for (int i = 0; i < 50; ++i) mapper->insert(scan, Pose2(0.0, 0.0, 0.0));
  const OccupancyGrid grid = mapper->grid();
  int col = 0, row = 0;
  ASSERT_TRUE(grid.world_to_cell({2.0 + 1e-6, 0.0}, &col, &row));
  EXPECT_FLOAT_EQ(mapper->log_odds(col, row), static_cast<float>(config.log_odds_max));
  ASSERT_TRUE(grid.world_to_cell({1.0, 0.0}, &col, &row));
  EXPECT_FLOAT_EQ(mapper->log_odds(col, row), static_cast<float>(config.log_odds_min));
}

TEST(OccupancyMapping, RejectsBadConfig) {
  OccupancyMappingConfig config;
  config.resolution_m = 0.0;
  const Status s = validate(config);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().find("mapping.resolution_m"), std::string::npos);
  config = {};
  config.log_odds_miss = 0.1;
  EXPECT_FALSE(validate(config).ok());
  EXPECT_FALSE(build_occupancy_grid({}, OccupancyMappingConfig{}).ok());
}

}  // namespace
}  // namespace psoloc
