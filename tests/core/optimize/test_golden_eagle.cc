#include "core/optimize/golden_eagle.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/core/optimize/optimizer_test_problems.h"

namespace psoloc {
namespace {

using testing::EvaluationLog;

OptimizationResult run_geo(const OptimizationProblem& problem, uint64_t seed,
                           const GeoConfig& config = {}) {
  return GoldenEagle(config, StoppingCriteria{}).minimize(problem, seed);
}

TEST(GoldenEagle, ConvergesOnAShiftedSphere) {
  const OptimizationProblem problem{testing::cube(3, -5.0, 5.0),
                                    testing::batch_of(testing::shifted_sphere), nullptr};
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    const double best = run_geo(problem, seed).best_fitness;
    EXPECT_LT(best, 1e-8) << "seed " << seed;
  }
}

TEST(GoldenEagle, FindsTheGlobalBasinOfRastrigin2D) {
  const OptimizationProblem problem{testing::cube(2, -5.12, 5.12),
                                    testing::batch_of(testing::rastrigin), nullptr};
  int found = 0;
  for (uint64_t seed = 1; seed <= 10; ++seed) {
    const double best = run_geo(problem, seed).best_fitness;
    if (best < 0.1) ++found;  // the nearest local minima are at ~1
  }
  EXPECT_GE(found, 9);
}

TEST(GoldenEagle, ConvergesOnAckley3D) {
  const OptimizationProblem problem{testing::cube(3, -32.768, 32.768),
                                    testing::batch_of(testing::ackley), nullptr};
  int found = 0;
  for (uint64_t seed = 1; seed <= 10; ++seed) {
    const double best = run_geo(problem, seed).best_fitness;
    if (best < 1e-2) ++found;  // the first local minima are at ~2.6
  }
  EXPECT_GE(found, 9);
}

TEST(GoldenEagle, WorksInOneDimensionWhereThereIsNoCruiseDirection) {
  const OptimizationProblem problem{testing::cube(1, -5.0, 5.0),
                                    testing::batch_of(testing::shifted_sphere), nullptr};
  const OptimizationResult result = run_geo(problem, 3);
  EXPECT_NEAR(result.best[0], 1.0, 1e-3);
}

TEST(GoldenEagle, ZeroPropensitiesLeaveEveryEagleWhereItStarted) {
  GeoConfig config;
  config.attack_propensity_initial = config.attack_propensity_final = 0.0;
  config.cruise_propensity_initial = config.cruise_propensity_final = 0.0;
  auto log = std::make_shared<EvaluationLog>();
  const OptimizationProblem problem{testing::pose_box(),
                                    testing::batch_of(testing::heading_bowl, log), nullptr};
  const OptimizationResult result = run_geo(problem, 5, config);
  ASSERT_GE(log->batches.size(), 2u);
  EXPECT_EQ(result.final_population, log->batches.front());
  EXPECT_EQ(result.best_fitness, result.final_fitness.minCoeff());
}

TEST(GoldenEagle, EaglesSittingOnTheirPreySkipTheMoveAndTheEvaluation) {
  // All eagles start on one point, so every attack vector is zero (Algorithm 3 line 10).
  auto log = std::make_shared<EvaluationLog>();
  const OptimizationProblem problem{
      testing::pose_box(), testing::batch_of(testing::heading_bowl, log),
      [](Rng&, Eigen::Ref<Eigen::VectorXd> x) { x << 2.0, 1.0, 0.5; }};
  const OptimizationResult result = run_geo(problem, 5);
  EXPECT_EQ(result.iterations, 100);
  EXPECT_EQ(result.evaluations, 70);
  EXPECT_EQ(log->batches.size(), 1u);
  EXPECT_EQ(result.convergence.back(), result.best_fitness);
}

TEST(GoldenEagle, MemoriesAreTheBestEachEagleVisited) {
  auto log = std::make_shared<EvaluationLog>();
  const OptimizationProblem problem{testing::cube(2, -5.12, 5.12),
                                    testing::batch_of(testing::rastrigin, log), nullptr};
  const OptimizationResult result = run_geo(problem, 2);
  // Batches hold only the eagles that moved, so compare against the best of all
  // evaluated points instead: memory holds values that were evaluated, and the
  // overall best memory is the best evaluation.
  double best_seen = std::numeric_limits<double>::infinity();
  for (const auto& batch : log->batches) {
    for (Eigen::Index i = 0; i < batch.cols(); ++i)
      best_seen = std::min(best_seen, testing::rastrigin(batch.col(i)));
  }
  EXPECT_DOUBLE_EQ(result.best_fitness, best_seen);
  // The first batch is the whole flock in order: memories only ever improve on it.
  for (Eigen::Index i = 0; i < 70; ++i) {
    EXPECT_LE(result.memory_fitness[i], testing::rastrigin(log->batches.front().col(i)));
  }
}

}  // namespace
}  // namespace psoloc
