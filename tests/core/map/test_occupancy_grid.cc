#include "core/map/occupancy_grid.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace psoloc {
namespace {

OccupancyGrid grid_3x2() {
  OccupancyGrid grid;
  grid.width = 3;
  grid.height = 2;
  grid.resolution_m = 0.5;
  grid.origin = Pose2(1.0, 2.0, 0.0);
  grid.cells = {0, 100, -1, 50, 20, 65};
  return grid;
}

TEST(OccupancyGrid, CellAccessorsUseThresholds) {
  const OccupancyGrid grid = grid_3x2();
  EXPECT_EQ(grid.at(1, 0), 100);
  EXPECT_TRUE(grid.is_occupied(1, 0));
  EXPECT_TRUE(grid.is_occupied(2, 1));  // 65 >= 65
  EXPECT_TRUE(grid.is_free(0, 0));
  EXPECT_TRUE(grid.is_free(1, 1));   // 20 <= 20
  EXPECT_FALSE(grid.is_free(2, 0));  // unknown
  EXPECT_FALSE(grid.is_occupied(2, 0));
  EXPECT_FALSE(grid.is_free(0, 1));  // 50: in between
}

TEST(OccupancyGrid, CellCentreAndWorldToCellRoundTrip) {
  const OccupancyGrid grid = grid_3x2();
  const Eigen::Vector2d c = grid.cell_center(2, 1);
  EXPECT_NEAR(c.x(), 1.0 + 2.5 * 0.5, 1e-12);
  EXPECT_NEAR(c.y(), 2.0 + 1.5 * 0.5, 1e-12);
  int col = -1;
  int row = -1;
  ASSERT_TRUE(grid.world_to_cell(c, &col, &row));
  EXPECT_EQ(col, 2);
  EXPECT_EQ(row, 1);
  EXPECT_FALSE(grid.world_to_cell({0.99, 2.1}, &col, &row));
  EXPECT_FALSE(grid.world_to_cell({1.1, 3.01}, &col, &row));
  EXPECT_FALSE(grid.world_to_cell({std::nan(""), 2.1}, &col, &row));
}

TEST(OccupancyGrid, RotatedOriginAppliesYaw) {
  OccupancyGrid grid = grid_3x2();
  grid.origin = Pose2(1.0, 2.0, kPi / 2);
  // Cell (0, 0)'s centre at local (0.25, 0.25) rotates to (-0.25, 0.25).
  const Eigen::Vector2d c = grid.cell_center(0, 0);
  EXPECT_NEAR(c.x(), 0.75, 1e-12);
  EXPECT_NEAR(c.y(), 2.25, 1e-12);
  int col = -1;
  int row = -1;
  ASSERT_TRUE(grid.world_to_cell(grid.cell_center(2, 1), &col, &row));
  EXPECT_EQ(col, 2);
  EXPECT_EQ(row, 1);
  const auto [lo, hi] = grid.bounds();
  EXPECT_NEAR(lo.x(), 0.0, 1e-12);
  EXPECT_NEAR(hi.x(), 1.0, 1e-12);
  EXPECT_NEAR(lo.y(), 2.0, 1e-12);
  EXPECT_NEAR(hi.y(), 3.5, 1e-12);
}

TEST(OccupancyGrid, OccupiedCellCentres) {
  const std::vector<Eigen::Vector2d> centres = occupied_cell_centers(grid_3x2());
  ASSERT_EQ(centres.size(), 2u);
  EXPECT_NEAR(centres[0].x(), 1.75, 1e-12);
  EXPECT_NEAR(centres[0].y(), 2.25, 1e-12);
}

TEST(OccupancyGridValidate, NamesTheField) {
  EXPECT_TRUE(validate(grid_3x2()).ok());
  OccupancyGrid grid = grid_3x2();
  grid.width = 0;
  EXPECT_THAT(validate(grid).error(), ::testing::HasSubstr("width"));
  grid = grid_3x2();
  grid.resolution_m = -0.1;
  EXPECT_THAT(validate(grid).error(), ::testing::HasSubstr("resolution"));
  grid = grid_3x2();
  grid.cells.pop_back();
  EXPECT_THAT(validate(grid).error(), ::testing::HasSubstr("cells"));
  grid = grid_3x2();
  grid.cells[4] = 101;
  EXPECT_THAT(validate(grid).error(), ::testing::HasSubstr("cells[4]"));
  grid = grid_3x2();
  grid.origin.x = std::nan("");
  EXPECT_THAT(validate(grid).error(), ::testing::HasSubstr("origin"));
  grid = grid_3x2();
  grid.free_threshold = 70;
  EXPECT_THAT(validate(grid).error(), ::testing::HasSubstr("free_threshold"));
}

}  // namespace
}  // namespace psoloc
