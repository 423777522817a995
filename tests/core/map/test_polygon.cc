#include "core/map/polygon.h"

#include <gtest/gtest.h>

namespace psoloc {
namespace {

TEST(Polygon, SignedAreaFollowsWinding) {
  Polygon square = {{0.0, 0.0}, {4.0, 0.0}, {4.0, 3.2}, {0.0, 3.2}};
  EXPECT_NEAR(signed_area(square), 12.8, 1e-12);
  std::reverse(square.begin(), square.end());
  EXPECT_NEAR(signed_area(square), -12.8, 1e-12);
}

TEST(Polygon, CrossingNumberOnAConcaveL) {
  const Polygon l = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  EXPECT_TRUE(point_in_polygon({0.5, 0.5}, l));
  EXPECT_TRUE(point_in_polygon({0.5, 1.5}, l));
  EXPECT_TRUE(point_in_polygon({1.5, 0.5}, l));
  EXPECT_FALSE(point_in_polygon({1.5, 1.5}, l));  // the notch
  EXPECT_FALSE(point_in_polygon({-0.5, 0.5}, l));
  EXPECT_FALSE(point_in_polygon({2.5, 0.5}, l));
  // A ray through a vertex (y = 1 passes corners (2,1) and (1,1)) counts once.
  EXPECT_TRUE(point_in_polygon({0.5, 1.0}, l));
  EXPECT_FALSE(point_in_polygon({-1.0, 1.0}, l));
}

}  // namespace
}  // namespace psoloc
