// The free space of a wall map built from scans (core/mapping/wall_map_from_scans.h):
// exactly the grid's free cells from the same scans, so the localizer's search space
// on the wall map is the grid's, also where the walls do not close into a polygon.

#include "core/mapping/wall_map_from_scans.h"

#include <gtest/gtest.h>

#include "core/common/random.h"
#include "core/map/search_space.h"
#include "core/sim/simulation.h"

namespace psoloc {
namespace {

// A corridor that does not close: two long walls and one end wall, open at x = 6.
WallMap open_corridor() {
  WallMap map;
  map.segments = {{Eigen::Vector2d(0, 0), Eigen::Vector2d(6, 0)},
                  {Eigen::Vector2d(0, 1.6), Eigen::Vector2d(6, 1.6)},
                  {Eigen::Vector2d(0, 0), Eigen::Vector2d(0, 1.6)}};
  return map;
}

std::vector<PosedScan> corridor_scans() {
  SimulationConfig config;
  config.workspace = open_corridor();
  config.layout = single270_lidar_layout();
  config.path = {Pose2(0.6, 0.8, 0.0), Pose2(2.5, 0.7, 0.3), Pose2(4.5, 0.9, -0.2),
                 Pose2(3.0, 0.8, 3.1)};
  config.steps_between = 4;
  config.pcl_percent = 1.0;
  config.seed = 3;
  Result<SimulationResult> sim = run_simulation(config);
  EXPECT_TRUE(sim.ok()) << (sim.ok() ? "" : sim.error());
  std::vector<PosedScan> scans;
  for (const LogScan& s : sim->log.scans) scans.push_back({*s.true_pose, s.scan});
  return scans;
}

TEST(WallMapFromScans, FreeSpaceIsTheGridsFreeCells) {
  const std::vector<PosedScan> scans = corridor_scans();
  Result<WallMapBuild> build =
      build_wall_map_from_scans(scans, LineExtractionConfig{}, OccupancyMappingConfig{});
  ASSERT_TRUE(build.ok()) << build.error();
  ASSERT_TRUE(build->map.free_space.has_value());
  const OccupancyGrid& free = *build->map.free_space;
  const OccupancyGrid& grid = build->grid;
  ASSERT_EQ(free.width, grid.width);
  ASSERT_EQ(free.height, grid.height);
  size_t free_cells = 0;
  for (int row = 0; row < grid.height; ++row) {
    for (int col = 0; col < grid.width; ++col) {
      EXPECT_EQ(free.is_free(col, row), grid.is_free(col, row)) << col << ", " << row;
      EXPECT_FALSE(free.is_occupied(col, row)) << "the walls are the wall map's, not the grid's";
      free_cells += grid.is_free(col, row);
    }
  }
  EXPECT_GT(free_cells, 0U);

  // The localizer's search space: the same answers on the wall map as on the grid.
  const auto wall_space = make_search_space(Map(build->map));
  const auto grid_space = make_search_space(Map(grid));
  EXPECT_DOUBLE_EQ(wall_space->area_m2(), grid_space->area_m2());
  Rng rng(5);
  const auto [lo, hi] = grid.bounds();
  for (int i = 0; i < 5000; ++i) {
    const double y = rng.uniform(lo.y(), hi.y());
    const Eigen::Vector2d p(rng.uniform(lo.x(), hi.x()), y);
    ASSERT_EQ(wall_space->contains(p), grid_space->contains(p)) << p.transpose();
  }
}

TEST(WallMapFromScans, OpenCorridorHasItsFreeSpaceWhereTheRobotWas) {
  const std::vector<PosedScan> scans = corridor_scans();
  Result<WallMapBuild> build =
      build_wall_map_from_scans(scans, LineExtractionConfig{}, OccupancyMappingConfig{});
  ASSERT_TRUE(build.ok()) << build.error();
  EXPECT_TRUE(build->map.polygons.empty()) << "the corridor's walls do not close";
  const auto space = make_search_space(Map(build->map));
  for (const PosedScan& s : scans) {
    EXPECT_TRUE(space->contains(s.pose.translation())) << s.pose.translation().transpose();
  }
  // Behind the walls and far off the open end: nowhere a robot was or a beam went.
  EXPECT_FALSE(space->contains(Eigen::Vector2d(3.0, -0.6)));
  EXPECT_FALSE(space->contains(Eigen::Vector2d(3.0, 2.2)));
  EXPECT_FALSE(space->contains(Eigen::Vector2d(-0.6, 0.8)));
  EXPECT_FALSE(space->contains(Eigen::Vector2d(30.0, 0.8)));
}

}  // namespace
}  // namespace psoloc
