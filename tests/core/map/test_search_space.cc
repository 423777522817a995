#include "core/map/search_space.h"

#include <gtest/gtest.h>

#include <cmath>

namespace psoloc {
namespace {

// A 4 x 3.2 m room with a 1 x 1 m pillar, plus a free-standing wall.
WallMap room_with_pillar() {
  WallMap map;
  map.polygons.push_back({{1.0, 1.0}, {2.0, 1.0}, {2.0, 2.0}, {1.0, 2.0}});  // pillar first
  map.polygons.push_back({{0.0, 0.0}, {4.0, 0.0}, {4.0, 3.2}, {0.0, 3.2}});
  map.segments.push_back({{3.0, 0.5}, {3.0, 1.5}});
  return map;
}

TEST(WallMapSearchSpace, InsideTheOuterPolygonAndOutsideThePillar) {
  const auto space = make_search_space(Map(room_with_pillar()));
  EXPECT_TRUE(space->contains({0.5, 0.5}));
  EXPECT_TRUE(space->contains({3.5, 3.0}));
  EXPECT_FALSE(space->contains({1.5, 1.5}));  // in the pillar
  EXPECT_FALSE(space->contains({-0.1, 1.0}));
  EXPECT_FALSE(space->contains({2.0, 3.3}));
  EXPECT_NEAR(space->area_m2(), 12.8 - 1.0, 1e-12);
  const auto [lo, hi] = space->bounds();
  EXPECT_EQ(lo, Eigen::Vector2d(0.0, 0.0));
  EXPECT_EQ(hi, Eigen::Vector2d(4.0, 3.2));
}

TEST(WallMapSearchSpace, SamplesAreInsideAndUniform) {
  const auto space = make_search_space(Map(room_with_pillar()));
  Rng rng(7);
  constexpr int kSamples = 40000;
  int left_half = 0;
  for (int i = 0; i < kSamples; ++i) {
    const Eigen::Vector2d p = space->sample(rng);
    ASSERT_TRUE(space->contains(p)) << p.transpose();
    if (p.x() < 2.0) ++left_half;
  }
  // Left half of the room: 6.4 - 1 (pillar) of 11.8 m^2. 4 sigma ~ 0.01.
  EXPECT_NEAR(static_cast<double>(left_half) / kSamples, 5.4 / 11.8, 0.01);
}

TEST(WallMapSearchSpace, SameSeedSameSamples) {
  const auto space = make_search_space(Map(room_with_pillar()));
  Rng a(3);
  Rng b(3);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(space->sample(a), space->sample(b));
}

TEST(WallMapSearchSpace, NoPolygonMeansTheWallsBoundingBox) {
  WallMap map;
  map.segments.push_back({{0.0, 0.0}, {2.0, 0.0}});
  map.segments.push_back({{0.0, 1.0}, {2.0, 1.0}});
  const auto space = make_search_space(Map(map));
  EXPECT_TRUE(space->contains({1.0, 0.5}));
  EXPECT_FALSE(space->contains({1.0, 1.5}));
  EXPECT_NEAR(space->area_m2(), 2.0, 1e-12);
  Rng rng(1);
  for (int i = 0; i < 100; ++i) EXPECT_TRUE(space->contains(space->sample(rng)));
}

TEST(WallMapSearchSpace, SliverFallsBackToInsidePoints) {
  // A thin diagonal sliver: 5e-7 of its bounding box, so rejection fails.
  WallMap map;
  map.polygons.push_back({{0.0, 0.0}, {1000.0, 1000.0}, {1000.0, 1000.001}});
  const auto space = make_search_space(Map(map));
  Rng rng(5);
  for (int i = 0; i < 20; ++i) EXPECT_TRUE(space->contains(space->sample(rng)));
}

OccupancyGrid ring_grid(double yaw) {
  // 10 x 8 cells, occupied border, one unknown cell inside.
  OccupancyGrid grid;
  grid.width = 10;
  grid.height = 8;
  grid.resolution_m = 0.1;
  grid.origin = Pose2(-1.0, 0.5, yaw);
  grid.cells.assign(80, OccupancyGrid::kFree);
  for (int row = 0; row < 8; ++row) {
    for (int col = 0; col < 10; ++col) {
      if (row == 0 || row == 7 || col == 0 || col == 9) grid.cells[row * 10 + col] = 100;
    }
  }
  grid.cells[3 * 10 + 4] = OccupancyGrid::kUnknown;
  return grid;
}

TEST(GridSearchSpace, FreeCellsOnly) {
  const OccupancyGrid grid = ring_grid(0.0);
  const auto space = make_search_space(Map(grid));
  EXPECT_NEAR(space->area_m2(), (8 * 6 - 1) * 0.01, 1e-12);
  EXPECT_TRUE(space->contains(grid.cell_center(1, 1)));
  EXPECT_FALSE(space->contains(grid.cell_center(0, 0)));  // occupied
  EXPECT_FALSE(space->contains(grid.cell_center(4, 3)));  // unknown
  EXPECT_FALSE(space->contains({5.0, 5.0}));              // off the grid
  const auto [lo, hi] = space->bounds();
  EXPECT_NEAR(lo.x(), -0.9, 1e-12);
  EXPECT_NEAR(hi.y(), 0.5 + 0.7, 1e-12);
}

TEST(GridSearchSpace, SamplesCoverFreeCellsUniformlyWithRotation) {
  const OccupancyGrid grid = ring_grid(0.7);
  const auto space = make_search_space(Map(grid));
  Rng rng(11);
  std::vector<int> hits(80, 0);
  constexpr int kSamples = 47000;
  for (int i = 0; i < kSamples; ++i) {
    const Eigen::Vector2d p = space->sample(rng);
    int col = 0;
    int row = 0;
    ASSERT_TRUE(grid.world_to_cell(p, &col, &row));
    ASSERT_TRUE(grid.is_free(col, row));
    ++hits[row * 10 + col];
  }
  for (int row = 1; row < 7; ++row) {
    for (int col = 1; col < 9; ++col) {
      if (row == 3 && col == 4) continue;
      EXPECT_NEAR(hits[row * 10 + col], 1000, 150) << col << "," << row;  // ~4.7 sigma
    }
  }
}

TEST(GridSearchSpace, NoFreeCellContainsNothing) {
  OccupancyGrid grid = ring_grid(0.0);
  grid.cells.assign(80, OccupancyGrid::kUnknown);
  const auto space = make_search_space(Map(grid));
  EXPECT_EQ(space->area_m2(), 0.0);
  Rng rng(1);
  EXPECT_FALSE(space->contains(space->sample(rng)));
}

}  // namespace
}  // namespace psoloc
