#include "core/localize/hypotheses.h"

#include <gtest/gtest.h>

#include <vector>

namespace psoloc {
namespace {

OptimizationResult run_with_memory(const std::vector<Hypothesis>& memory) {
  OptimizationResult run;
  run.memory.resize(3, static_cast<Eigen::Index>(memory.size()));
  run.memory_fitness.resize(static_cast<Eigen::Index>(memory.size()));
  for (size_t k = 0; k < memory.size(); ++k) {
    const auto i = static_cast<Eigen::Index>(k);
    run.memory.col(i) << memory[k].pose.x, memory[k].pose.y, memory[k].pose.theta;
    run.memory_fitness(i) = memory[k].fitness;
  }
  run.best = run.memory.col(0);
  run.best_fitness = memory.front().fitness;
  return run;
}

TEST(DistinctMinima, OnePerBasinBestFirstWithinTheMargin) {
  const OptimizationResult run =
      run_with_memory({{Pose2(1.0, 1.0, 0.0), 0.02},
                       {Pose2(1.05, 1.0, 0.1), 0.021},  // same basin
                       {Pose2(3.0, 2.0, 3.0), 0.03},
                       {Pose2(1.0, 1.0, 2.0), 0.035},  // turned: distinct
                       {Pose2(2.0, 0.5, 1.0), 0.2}});  // beyond margin
  const std::vector<Hypothesis> h = distinct_minima(run, 5, 0.3, 0.5, 0.02);
  ASSERT_EQ(h.size(), 3u);
  EXPECT_DOUBLE_EQ(h[0].fitness, 0.02);
  EXPECT_DOUBLE_EQ(h[1].pose.x, 3.0);
  EXPECT_DOUBLE_EQ(h[2].pose.theta, 2.0);
  EXPECT_EQ(distinct_minima(run, 1, 0.3, 0.5, 0.02).size(), 1u);
}

TEST(MergeHypotheses, KeepsTheBetterOfOneBasinAndCutsToCapacity) {
  std::vector<Hypothesis> pool = {{Pose2(1.0, 1.0, 0.0), 0.05}, {Pose2(3.0, 2.0, 3.0), 0.06}};
  merge_hypotheses(&pool, {{Pose2(1.02, 1.0, 0.0), 0.03}, {Pose2(2.0, 0.5, 1.0), 0.04}}, 8, 0.3,
                   0.5);
  ASSERT_EQ(pool.size(), 3u);
  EXPECT_DOUBLE_EQ(pool[0].fitness, 0.03);  // the better twin of the (1, 1) basin replaced it
  EXPECT_DOUBLE_EQ(pool[0].pose.x, 1.02);
  EXPECT_DOUBLE_EQ(pool[1].fitness, 0.04);
  EXPECT_DOUBLE_EQ(pool[2].fitness, 0.06);
  merge_hypotheses(&pool, {}, 2, 0.3, 0.5);
  ASSERT_EQ(pool.size(), 2u);
  EXPECT_DOUBLE_EQ(pool[1].fitness, 0.04);
}

}  // namespace
}  // namespace psoloc
