#include "core/distance/distance_field.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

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
  grid.cells.resize(size_t{40} * 30);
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

// transformed_sum (the fused fitness loop) against lookup() point by point, with
// paired loads and with four gathers per point, each fitness kernel this CPU runs, a
// wall map and a rotated grid, point counts that do not fill the last block, points
// beyond the field, and a cap.
TEST(DistanceField, TransformedSumMatchesLookupsPairedAndGathered) {
  DistanceConfig config;
  config.field_resolution_m = 0.05;
  config.field_margin_m = 0.5;
  const Map maps[] = {Map(room()), Map(random_grid(36, 0.6))};
  for (const Map& map : maps) {
    for (const FitnessKernel kernel : {FitnessKernel::kPortable, FitnessKernel::kAvx2}) {
      if (!fitness_kernel_supported(kernel)) continue;
      SCOPED_TRACE(to_string(kernel));
      auto paired = DistanceField::build(map, config);
      auto gathered = DistanceField::build(map, config, DistanceField::kDefaultMaxNodes, 0);
      ASSERT_TRUE(paired.ok() && gathered.ok());
      ASSERT_TRUE(paired->paired_loads());
      ASSERT_FALSE(gathered->paired_loads());
      ASSERT_TRUE(paired->set_fitness_kernel(kernel).ok());
      ASSERT_TRUE(gathered->set_fitness_kernel(kernel).ok());
      Rng rng(37);
      for (int trial = 0; trial < 300; ++trial) {
        std::vector<Eigen::Vector2f> points(1 + rng.uniform_index(21));
        for (Eigen::Vector2f& p : points) {
          // Up to 6 m from the robot: some land beyond the field's 0.5 m margin.
          p = Eigen::Vector2f(static_cast<float>(rng.uniform(-6.0, 6.0)),
                              static_cast<float>(rng.uniform(-6.0, 6.0)));
        }
        // Headings far outside [-pi, pi) too: the sum must not depend on the wrap.
        const Pose2 pose(rng.uniform(-1.0, 5.0), rng.uniform(-1.0, 4.0), rng.uniform(-40.0, 40.0));
        const float cap = trial % 2 == 0 ? std::numeric_limits<float>::infinity() : 0.3f;
        double expected = 0.0;
        for (const Eigen::Vector2f& p : points) {
          expected += std::min(paired->distance(pose * p.cast<double>()), static_cast<double>(cap));
        }
        const DistanceField::BlockedPoints blocked = DistanceField::block_points(points);
        // Float transforms of points up to ~10 m from the origin: ~1e-5 m per point.
        const double tolerance = 1e-4 * static_cast<double>(points.size());
        ASSERT_NEAR(paired->transformed_sum(pose.x, pose.y, pose.theta, blocked, cap), expected,
                    tolerance)
            << "paired, trial " << trial;
        ASSERT_NEAR(gathered->transformed_sum(pose.x, pose.y, pose.theta, blocked, cap), expected,
                    tolerance)
            << "gathered, trial " << trial;
      }
    }
  }
}

TEST(DistanceField, PairedLoadsUpToTheNodeLimitAndCopiesKeepTheirOwnData) {
  DistanceConfig config;
  config.field_resolution_m = 0.1;
  config.field_margin_m = 0.3;
  constexpr size_t kNodes = size_t{47} * 39;  // see NodesOfARoomAreExact
  auto paired = DistanceField::build(Map(room()), config, DistanceField::kDefaultMaxNodes, kNodes);
  auto gathered =
      DistanceField::build(Map(room()), config, DistanceField::kDefaultMaxNodes, kNodes - 1);
  ASSERT_TRUE(paired.ok() && gathered.ok());
  EXPECT_TRUE(paired->paired_loads());
  EXPECT_FALSE(gathered->paired_loads());
  EXPECT_EQ(paired->memory_bytes(), kNodes * sizeof(float));
  // The kernel points into each copy's own nodes.
  const DistanceField copy = *paired;
  paired = gathered;
  const std::vector<Eigen::Vector2f> point = {{0.5f, 0.25f}};  // lands at (1.5, 1.25)
  EXPECT_TRUE(copy.paired_loads());
  EXPECT_NEAR(copy.transformed_sum(1.0, 1.0, 0.0, DistanceField::block_points(point), 10.0f), 1.25,
              1e-5);
}

}  // namespace
}  // namespace psoloc
