#include "core/map/wall_map.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/map/map.h"

namespace psoloc {
namespace {

WallMap room() {
  WallMap map;
  map.polygons.push_back({{0.0, 0.0}, {4.0, 0.0}, {4.0, 3.2}, {0.0, 3.2}});
  map.segments.push_back({{1.0, 1.0}, {1.5, 1.0}});
  return map;
}

TEST(WallMap, WallsIncludeTheClosingEdgeThenTheSegments) {
  const std::vector<Segment> walls = room().walls();
  ASSERT_EQ(walls.size(), 5u);
  EXPECT_EQ(walls[3].a, Eigen::Vector2d(0.0, 3.2));
  EXPECT_EQ(walls[3].b, Eigen::Vector2d(0.0, 0.0));
  EXPECT_EQ(walls[4].a, Eigen::Vector2d(1.0, 1.0));
}

TEST(WallMap, CornersAndBounds) {
  WallMap map = room();
  map.segments.push_back({{-1.0, 2.0}, {5.0, 4.0}});
  EXPECT_EQ(map.corners().size(), 8u);
  const auto [lo, hi] = map.bounds();
  EXPECT_EQ(lo, Eigen::Vector2d(-1.0, 0.0));
  EXPECT_EQ(hi, Eigen::Vector2d(5.0, 4.0));
}

TEST(WallMapValidate, AcceptsARoom) { EXPECT_TRUE(validate(room()).ok()); }

TEST(WallMapValidate, RejectsAnEmptyMap) {
  const Status status = validate(WallMap{});
  ASSERT_FALSE(status.ok());
  EXPECT_THAT(status.error(), ::testing::HasSubstr("no walls"));
}

TEST(WallMapValidate, NamesTheNonFiniteCorner) {
  WallMap map = room();
  map.polygons[0][2].y() = std::numeric_limits<double>::quiet_NaN();
  const Status status = validate(map);
  ASSERT_FALSE(status.ok());
  EXPECT_THAT(status.error(), ::testing::HasSubstr("polygons[0][2].y"));
}

TEST(WallMapValidate, RejectsPolygonsWithTooFewCornersAndZeroLengthWalls) {
  WallMap map = room();
  map.polygons.push_back({{0.0, 0.0}, {1.0, 0.0}});
  EXPECT_THAT(validate(map).error(), ::testing::HasSubstr("polygons[1]"));

  map = room();
  map.polygons[0][1] = map.polygons[0][0];
  EXPECT_THAT(validate(map).error(), ::testing::HasSubstr("zero-length"));

  map = room();
  map.segments[0].b = map.segments[0].a;
  EXPECT_THAT(validate(map).error(), ::testing::HasSubstr("segments[0]"));
}

TEST(MapValidate, DispatchesOnTheVariant) {
  EXPECT_TRUE(validate(Map(room())).ok());
  EXPECT_FALSE(validate(Map(WallMap{})).ok());
  EXPECT_FALSE(validate(Map(OccupancyGrid{})).ok());
  EXPECT_TRUE(is_wall_map(Map(room())));
}

}  // namespace
}  // namespace psoloc
