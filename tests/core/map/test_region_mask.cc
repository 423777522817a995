#include "core/map/region_mask.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/common/random.h"
#include "core/map/polygon.h"

namespace psoloc {
namespace {

// A concave outer wall (an L with a notch), a square pillar and a rotated
// triangle inside, and a pillar standing outside.
std::vector<Polygon> region() {
  return {
      {{0.0, 0.0}, {6.0, 0.0}, {6.0, 2.0}, {3.0, 2.5}, {3.0, 4.0}, {0.0, 4.0}},
      {{1.0, 1.0}, {1.5, 1.0}, {1.5, 1.5}, {1.0, 1.5}},
      {{4.0, 0.5}, {5.2, 0.9}, {4.3, 1.6}},
      {{7.0, 3.0}, {7.5, 3.0}, {7.5, 3.5}},
  };
}

bool exact(const std::vector<Polygon>& polygons, const Eigen::Vector2d& p) {
  if (!point_in_polygon(p, polygons[0])) return false;
  for (size_t i = 1; i < polygons.size(); ++i) {
    if (point_in_polygon(p, polygons[i])) return false;
  }
  return true;
}

TEST(RegionMask, KnownCellsAgreeWithTheExactTestEverywhere) {
  const std::vector<Polygon> polygons = region();
  const auto test = [&](const Eigen::Vector2d& p) { return exact(polygons, p); };
  for (int side : {3, 16, 256}) {
    const RegionMask mask({0.0, 0.0}, {6.0, 4.0}, polygons, test, side);
    ASSERT_GT(mask.width(), 0);
    Rng rng(11);
    int known = 0;
    constexpr int kPoints = 100000;
    for (int i = 0; i < kPoints; ++i) {
      const Eigen::Vector2d p(rng.uniform(-1.0, 7.0), rng.uniform(-1.0, 5.0));
      const RegionMask::State state = mask.state(p);
      if (state == RegionMask::State::kUnknown) continue;
      if (p.x() >= 0.0 && p.x() <= 6.0 && p.y() >= 0.0 && p.y() <= 4.0) ++known;
      ASSERT_EQ(state == RegionMask::State::kInside, test(p))
          << "side " << side << " at " << p.transpose();
    }
    // Points on corners, edges and the raster's own cell boundaries.
    for (const Polygon& polygon : polygons) {
      for (size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
        for (double t : {0.0, 0.25, 0.5, 1.0}) {
          const Eigen::Vector2d p = polygon[j] + t * (polygon[i] - polygon[j]);
          EXPECT_EQ(mask.state(p), RegionMask::State::kUnknown) << p.transpose();
        }
      }
    }
    for (int row = 0; row <= mask.height(); ++row) {
      for (int col = 0; col <= mask.width(); ++col) {
        const Eigen::Vector2d p(-mask.cell_size_m() + col * mask.cell_size_m(),
                                -mask.cell_size_m() + row * mask.cell_size_m());
        const RegionMask::State state = mask.state(p);
        if (state != RegionMask::State::kUnknown) {
          ASSERT_EQ(state == RegionMask::State::kInside, test(p)) << p.transpose();
        }
      }
    }
    if (side == 256) {
      // Only cells along the edges are unknown: most points of the box (half of
      // all the points) need no exact test.
      EXPECT_GT(known, kPoints / 2 * 85 / 100);
    }
  }
}

TEST(RegionMask, OffTheRasterAndDegenerateBoxesAreUnknown) {
  const std::vector<Polygon> polygons = region();
  const auto test = [&](const Eigen::Vector2d& p) { return exact(polygons, p); };
  const RegionMask mask({0.0, 0.0}, {6.0, 4.0}, polygons, test);
  EXPECT_EQ(mask.state({-5.0, 1.0}), RegionMask::State::kUnknown);
  EXPECT_EQ(mask.state({1.0, 50.0}), RegionMask::State::kUnknown);
  EXPECT_EQ(mask.state({std::nan(""), 1.0}), RegionMask::State::kUnknown);
  EXPECT_EQ(mask.state({0.5, 0.5}), RegionMask::State::kInside);
  EXPECT_EQ(mask.state({1.25, 1.25}), RegionMask::State::kOutside);  // in the pillar
  EXPECT_EQ(mask.state({5.0, 3.5}), RegionMask::State::kOutside);    // in the notch

  const RegionMask empty;
  EXPECT_EQ(empty.state({0.5, 0.5}), RegionMask::State::kUnknown);
  const RegionMask flat({0.0, 0.0}, {0.0, 0.0}, polygons, test);
  EXPECT_EQ(flat.state({0.0, 0.0}), RegionMask::State::kUnknown);
  const RegionMask nan_box({0.0, 0.0}, {std::nan(""), 1.0}, polygons, test);
  EXPECT_EQ(nan_box.state({0.5, 0.5}), RegionMask::State::kUnknown);
}

}  // namespace
}  // namespace psoloc
