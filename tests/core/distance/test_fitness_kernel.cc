#include "core/distance/fitness_kernel.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "core/common/random.h"
#include "core/distance/distance_field.h"

namespace psoloc {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

WallMap room_with_pillar() {
  WallMap map;
  map.polygons.push_back({{0.0, 0.0}, {4.0, 0.0}, {4.0, 3.2}, {0.0, 3.2}});
  map.polygons.push_back({{2.6, 1.8}, {3.0, 1.8}, {3.0, 2.2}, {2.6, 2.2}});
  map.segments.push_back({{1.0, 1.0}, {1.5, 1.0}});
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
  for (auto& c : grid.cells) c = rng.uniform() < 0.05 ? 100 : 0;
  return grid;
}

// A pose for trial `trial`: mostly random (headings far outside [-pi, pi) too), some
// with NaN, infinite or huge components.
Pose2 trial_pose(Rng& rng, int trial) {
  Pose2 pose(rng.uniform(-2.0, 6.0), rng.uniform(-2.0, 5.0), rng.uniform(-40.0, 40.0));
  switch (trial % 23) {
    case 0:
      pose.x = kNaN;
      break;
    case 1:
      pose.theta = kNaN;
      break;
    case 2:
      pose.y = kInf;
      break;
    case 3:
      pose.x = -kInf;
      break;
    case 4:
      pose.y = 1e30;
      break;
    case 5:
      pose.theta = 3e6;  // past fast_sincos's reduction range: libm
      break;
    default:
      break;
  }
  return pose;
}

TEST(FitnessKernel, PortableAlwaysRunsAndTheBestIsSupported) {
  EXPECT_TRUE(fitness_kernel_supported(FitnessKernel::kPortable));
  EXPECT_TRUE(fitness_kernel_supported(best_fitness_kernel()));
  EXPECT_EQ(to_string(FitnessKernel::kPortable), "portable");
  EXPECT_EQ(to_string(FitnessKernel::kAvx2), "avx2");
#if !defined(__x86_64__)
  EXPECT_FALSE(fitness_kernel_supported(FitnessKernel::kAvx2));
#endif
}

TEST(FitnessKernel, FieldStartsWithTheBestAndCopiesKeepTheChoice) {
  auto field = DistanceField::build(Map(room_with_pillar()), DistanceConfig{});
  ASSERT_TRUE(field.ok()) << field.error();
  EXPECT_EQ(field->fitness_kernel(), best_fitness_kernel());
  ASSERT_TRUE(field->set_fitness_kernel(FitnessKernel::kPortable).ok());
  const DistanceField copy = *field;
  EXPECT_EQ(copy.fitness_kernel(), FitnessKernel::kPortable);
  const Status avx2 = field->set_fitness_kernel(FitnessKernel::kAvx2);
  EXPECT_EQ(avx2.ok(), fitness_kernel_supported(FitnessKernel::kAvx2));
  if (!avx2.ok()) {
    EXPECT_NE(avx2.error().find("fitness_kernel"), std::string::npos) << avx2.error();
    EXPECT_EQ(field->fitness_kernel(), FitnessKernel::kPortable);  // unchanged
  }
}

// The AVX2 kernel gives exactly the portable kernel's sums: paired loads and
// gathers, a wall map and grids with and without a rotated origin, every point
// count from 0 to 41 (every padding tail), points far beyond the field, NaN,
// infinite and huge poses, with and without a cap.
TEST(FitnessKernel, Avx2SumsAreBitIdenticalToPortable) {
  if (!fitness_kernel_supported(FitnessKernel::kAvx2)) {
    GTEST_SKIP() << "this CPU (or a non-x86-64 build) has no AVX2: nothing to compare";
  }
  DistanceConfig config;
  config.field_resolution_m = 0.05;
  config.field_margin_m = 0.5;
  const Map maps[] = {Map(room_with_pillar()), Map(random_grid(36, 0.6)),
                      Map(random_grid(37, 0.0))};
  int compared = 0;
  for (const Map& map : maps) {
    for (const size_t max_paired : {DistanceField::kMaxPairedNodes, size_t{0}}) {
      auto portable =
          DistanceField::build(map, config, DistanceField::kDefaultMaxNodes, max_paired);
      ASSERT_TRUE(portable.ok()) << portable.error();
      ASSERT_EQ(portable->paired_loads(), max_paired != 0);
      DistanceField avx2 = *portable;
      ASSERT_TRUE(portable->set_fitness_kernel(FitnessKernel::kPortable).ok());
      ASSERT_TRUE(avx2.set_fitness_kernel(FitnessKernel::kAvx2).ok());
      Rng rng(41);
      for (int trial = 0; trial < 1500; ++trial) {
        std::vector<Eigen::Vector2f> points(static_cast<size_t>(trial % 42));
        for (Eigen::Vector2f& p : points) {
          // Up to 8 m from the robot: many land beyond the field's 0.5 m margin.
          p = Eigen::Vector2f(static_cast<float>(rng.uniform(-8.0, 8.0)),
                              static_cast<float>(rng.uniform(-8.0, 8.0)));
        }
        const DistanceField::BlockedPoints blocked = DistanceField::block_points(points);
        const Pose2 pose = trial_pose(rng, trial);
        const float cap = trial % 3 == 0 ? std::numeric_limits<float>::infinity() : 0.3f;
        const double expected = portable->transformed_sum(pose.x, pose.y, pose.theta, blocked, cap);
        const double actual = avx2.transformed_sum(pose.x, pose.y, pose.theta, blocked, cap);
        EXPECT_EQ(actual, expected) << "paired " << portable->paired_loads() << ", trial " << trial
                                    << ", " << points.size() << " points";
        if ((std::isnan(pose.x) || std::isnan(pose.theta)) && !points.empty()) {
          // A NaN transform counts every point as the cap (float lane sums: near).
          const double all_capped = static_cast<double>(cap) * static_cast<double>(points.size());
          if (std::isinf(cap)) {
            EXPECT_EQ(actual, kInf) << "trial " << trial;
          } else {
            EXPECT_NEAR(actual, all_capped, 1e-5 * all_capped) << "trial " << trial;
          }
        }
        ++compared;
      }
    }
  }
  EXPECT_EQ(compared, 3 * 2 * 1500);
}

}  // namespace
}  // namespace psoloc
