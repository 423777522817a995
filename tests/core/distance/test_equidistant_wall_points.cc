#include "core/distance/equidistant_wall_points.h"

#include <gtest/gtest.h>

#include <limits>

#include "core/common/random.h"

namespace psoloc {
namespace {

TEST(EquidistantWallPoints, PointsIncludeEndsAndRespectTheSpacing) {
  std::vector<Eigen::Vector2d> points;
  append_wall_points({{0.0, 0.0}, {1.0, 0.0}}, 0.3, &points);
  ASSERT_EQ(points.size(), 5u);  // 4 intervals of 0.25
  EXPECT_EQ(points.front(), Eigen::Vector2d(0.0, 0.0));
  EXPECT_EQ(points.back(), Eigen::Vector2d(1.0, 0.0));
  EXPECT_NEAR(points[1].x(), 0.25, 1e-12);
  points.clear();
  append_wall_points({{0.0, 0.0}, {1.0, 0.0}}, 0.25, &points);
  EXPECT_EQ(points.size(), 5u);  // exactly divisible: no extra point
}

TEST(EquidistantWallPoints, RoomPointsAndDistances) {
  WallMap map;
  map.polygons.push_back({{0.0, 0.0}, {4.0, 0.0}, {4.0, 3.2}, {0.0, 3.2}});
  auto built = EquidistantWallPoints::build(Map(map), 0.1);
  ASSERT_TRUE(built.ok()) << built.error();
  // 41 + 33 + 41 + 33 points, corners counted once per wall.
  EXPECT_EQ((*built)->points().size(), 148u);
  EXPECT_NEAR((*built)->distance({2.0, 1.6}), 1.6, 1e-12);  // on a point's normal
  EXPECT_NEAR((*built)->distance({0.05, -1.0}), std::hypot(0.05, 1.0), 1e-12);
}

TEST(EquidistantWallPoints, NearestPointMatchesBruteForceOverThePoints) {
  Rng rng(41);
  WallMap map;
  for (int i = 0; i < 30; ++i) {
    const Eigen::Vector2d a(rng.uniform(0.0, 5.0), rng.uniform(0.0, 4.0));
    map.segments.push_back({a, a + Eigen::Vector2d(rng.normal(0.0, 1.0), rng.normal(0.0, 1.0))});
  }
  auto built = EquidistantWallPoints::build(Map(map), 0.07);
  ASSERT_TRUE(built.ok()) << built.error();
  const std::vector<Eigen::Vector2d>& points = (*built)->points();
  for (int i = 0; i < 5000; ++i) {
    const Eigen::Vector2d p(rng.uniform(-2.0, 7.0), rng.uniform(-2.0, 6.0));
    double best = std::numeric_limits<double>::infinity();
    for (const Eigen::Vector2d& q : points) best = std::min(best, (p - q).norm());
    ASSERT_NEAR((*built)->distance(p), best, 1e-9) << p.transpose();
  }
}

TEST(EquidistantWallPoints, GridPointsAreOccupiedCellCentres) {
  OccupancyGrid grid;
  grid.width = 3;
  grid.height = 3;
  grid.resolution_m = 1.0;
  grid.cells = {0, 0, 0, 0, 100, 0, 0, 0, 0};
  auto built = EquidistantWallPoints::build(Map(grid), 0.01);
  ASSERT_TRUE(built.ok());
  ASSERT_EQ((*built)->points().size(), 1u);
  EXPECT_NEAR((*built)->distance({0.5, 1.5}), 1.0, 1e-12);
}

}  // namespace
}  // namespace psoloc
