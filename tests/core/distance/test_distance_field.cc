#include "core/distance/distance_field.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/common/random.h"
#include "core/distance/exact_segment_distance.h"

namespace psoloc {
namespace {

WallMap room() {
  WallMap map;
  map.polygons.push_back({{0.0, 0.0}, {4.0, 0.0}, {4.0, 3.2}, {0.0, 3.2}});
  return map;
}

OccupancyGrid random_grid(uint64_t seed, double yaw) {
  Rng rng(seed);
  OccupancyGrid grid;
  grid.width = 40;
  grid.height = 30;
  grid.resolution_m = 0.05;
  grid.origin = Pose2(-0.7, 1.3, yaw);
  grid.cells.resize(40 * 30);
  for (auto& c : grid.cells) {
    const double u = rng.uniform();
    c = u < 0.04 ? 100 : (u < 0.1 ? -1 : 0);
  }
  return grid;
}

double brute_force_cells(const OccupancyGrid& grid, const Eigen::Vector2d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector2d& c : occupied_cell_centers(grid))
    best = std::min(best, (p - c).norm());
  return best;
}

TEST(DistanceField, NodesOfARoomAreExact) {
  DistanceConfig config;
  config.field_resolution_m = 0.1;
  config.field_margin_m = 0.3;
  auto field = DistanceField::build(Map(room()), config);
  ASSERT_TRUE(field.ok()) << field.error();
  // 4 m / 0.1 + 1 + 2 * 3 nodes across.
  EXPECT_EQ(field->width(), 47);
  EXPECT_EQ(field->height(), 39);
  EXPECT_NEAR(field->node_position(0, 0).x(), -0.3, 1e-12);
  for (int j = 0; j < field->height(); ++j) {
    for (int i = 0; i < field->width(); ++i) {
      const Eigen::Vector2d p = field->node_position(i, j);
      double exact = std::numeric_limits<double>::infinity();
      for (const Segment& s : room().walls()) exact = std::min(exact, distance_to_segment(p, s));
      ASSERT_NEAR(field->node_value(i, j), exact, 1e-6);
      ASSERT_NEAR(field->distance(p), exact, 1e-5);
    }
  }
  // Room centre.
  EXPECT_NEAR(field->distance({2.0, 1.6}), 1.6, 1e-5);
}

TEST(DistanceField, OutsideTheFieldAddsTheDistanceToTheBox) {
  DistanceConfig config;
  config.field_resolution_m = 0.05;
  config.field_margin_m = 0.5;
  auto field = DistanceField::build(Map(room()), config);
  ASSERT_TRUE(field.ok());
  EXPECT_NEAR(field->distance({-10.0, 1.6}), 10.0, 1e-4);
  EXPECT_NEAR(field->distance({14.0, 13.2}), std::hypot(10.0, 10.0), 1e-4);
  EXPECT_TRUE(std::isnan(field->lookup(std::nanf(""), 1.0f)));
}

TEST(DistanceField, GridFieldMatchesCellCentres) {
  for (double yaw : {0.0, 0.6}) {
    const OccupancyGrid grid = random_grid(31, yaw);
    DistanceConfig config;
    config.field_resolution_m = 0.02;  // finer than the grid's 0.05: nodes off the cells
    config.field_margin_m = 0.4;
    auto field = DistanceField::build(Map(grid), config);
    ASSERT_TRUE(field.ok()) << field.error();
    auto exact = ExactSegmentDistance::build(Map(grid));
    ASSERT_TRUE(exact.ok());
    Rng rng(32);
    const double bound = config.field_resolution_m / std::sqrt(2.0) + 1e-5;
    double worst = 0.0;
    for (int i = 0; i < 5000; ++i) {
      // Grid frame: the grid is 2.0 x 1.5 m; the field reaches 0.4 m past the outer
      // cell centres.
      const Eigen::Vector2d p =
          grid.origin * Eigen::Vector2d(rng.uniform(-0.35, 2.35), rng.uniform(-0.35, 1.85));
      const double truth = brute_force_cells(grid, p);
      ASSERT_NEAR((*exact)->distance(p), truth, 1e-9);
      const double err = std::abs(field->distance(p) - truth);
      ASSERT_LE(err, bound) << "yaw " << yaw << " at " << p.transpose();
      worst = std::max(worst, err);
    }
    std::cout << "grid field, yaw " << yaw << ": worst error " << worst << " m\n";
  }
}

TEST(DistanceField, OutsideAGridFieldIsAnUpperBound) {
  const OccupancyGrid grid = random_grid(34, 0.3);
  DistanceConfig config;
  config.field_margin_m = 0.2;
  auto field = DistanceField::build(Map(grid), config);
  ASSERT_TRUE(field.ok());
  Rng rng(35);
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector2d p =
        grid.origin * Eigen::Vector2d(rng.uniform(-5.0, 7.0), rng.uniform(-5.0, 6.5));
    const double truth = brute_force_cells(grid, p);
    const double d = field->distance(p);
    ASSERT_GE(d, truth - 0.02);
    ASSERT_LE(d, truth + 5.0);
  }
}

TEST(DistanceField, SameResolutionGridNodesSitOnCellCentres) {
  const OccupancyGrid grid = random_grid(33, 0.0);
  DistanceConfig config;
  config.field_resolution_m = grid.resolution_m;
  config.field_margin_m = 0.2;
  auto field = DistanceField::build(Map(grid), config);
  ASSERT_TRUE(field.ok());
  for (int row = 0; row < grid.height; row += 3) {
    for (int col = 0; col < grid.width; col += 3) {
      const Eigen::Vector2d c = grid.cell_center(col, row);
      EXPECT_NEAR(field->distance(c), brute_force_cells(grid, c), 1e-5);
      if (grid.is_occupied(col, row)) {
        EXPECT_NEAR(field->distance(c), 0.0, 1e-5);
      }
    }
  }
}

TEST(DistanceField, RefusesAFieldOverTheNodeCap) {
  DistanceConfig config;
  config.field_resolution_m = 0.001;  // 4000 x 3200 + margin > 1e6
  auto field = DistanceField::build(Map(room()), config, 1'000'000);
  ASSERT_FALSE(field.ok());
  EXPECT_THAT(field.error(), ::testing::HasSubstr("field_resolution_m"));
  EXPECT_THAT(field.error(), ::testing::HasSubstr("cap"));
}

}  // namespace
}  // namespace psoloc
