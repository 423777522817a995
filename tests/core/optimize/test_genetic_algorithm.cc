#include "core/optimize/genetic_algorithm.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "tests/core/optimize/optimizer_test_problems.h"

namespace psoloc {
namespace {

using testing::EvaluationLog;

OptimizationResult run_ga(const OptimizationProblem& problem, uint64_t seed,
                          const GaConfig& config = {}) {
  return GeneticAlgorithm(config, StoppingCriteria{}).minimize(problem, seed);
}

TEST(AdaptMutationRate, WaitsForSixGenerations) {
  const GaConfig config;
  const std::vector<double> five = {5.0, 5.0, 5.0, 5.0, 5.0};
  EXPECT_DOUBLE_EQ(adapt_mutation_rate(0.004, five, config), 0.004);
  EXPECT_DOUBLE_EQ(adapt_mutation_rate(0.004, {}, config), 0.004);
}

TEST(AdaptMutationRate, RaisesTheRateWithoutProgressAndLowersItWithProgress) {
  const GaConfig config;  // Fm = 2, [0.001, 0.05]
  // Generations g-6..g-4 average 4, g-3..g-1 average 3: progress (minimizing).
  const std::vector<double> improving = {5.0, 3.0, 4.0, 2.0, 4.0, 3.0};
  EXPECT_DOUBLE_EQ(adapt_mutation_rate(0.004, improving, config), 0.002);
  const std::vector<double> worsening = {3.0, 3.0, 3.0, 3.0, 4.0, 3.0};
  EXPECT_DOUBLE_EQ(adapt_mutation_rate(0.004, worsening, config), 0.008);
  // Equal averages are "no progress".
  const std::vector<double> flat = {1.0, 2.0, 3.0, 3.0, 2.0, 1.0};
  EXPECT_DOUBLE_EQ(adapt_mutation_rate(0.004, flat, config), 0.008);
}

TEST(AdaptMutationRate, UsesOnlyTheLastSixGenerations) {
  const GaConfig config;
  // The early 100s would make any window look like progress if they were included.
  const std::vector<double> history = {100.0, 100.0, 100.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0};
  EXPECT_DOUBLE_EQ(adapt_mutation_rate(0.004, history, config), 0.008);
}

TEST(AdaptMutationRate, ClampsToTheConfiguredRange) {
  GaConfig config;
  config.mutation_factor = 3.0;
  const std::vector<double> stalled(6, 1.0);
  const std::vector<double> improving = {2.0, 2.0, 2.0, 1.0, 1.0, 1.0};
  EXPECT_DOUBLE_EQ(adapt_mutation_rate(0.04, stalled, config), 0.05);
  EXPECT_DOUBLE_EQ(adapt_mutation_rate(0.002, improving, config), 0.001);
  EXPECT_DOUBLE_EQ(adapt_mutation_rate(0.001, improving, config), 0.001);
}

TEST(GeneticAlgorithm, ConvergesOnAShiftedSphere) {
  const OptimizationProblem problem{testing::cube(3, -5.0, 5.0),
                                    testing::batch_of(testing::shifted_sphere), nullptr};
  // Most runs get within ~0.05 of the centre. A run can stall at a Hamming
  // cliff (a dimension at 0111..1 when the optimum is past 1000..0), so the
  // bound for every run is looser.
  int close = 0;
  for (uint64_t seed = 1; seed <= 10; ++seed) {
    const double best = run_ga(problem, seed).best_fitness;
    EXPECT_LT(best, 0.5) << "seed " << seed;
    if (best < 2e-3) ++close;
  }
  EXPECT_GE(close, 7);
}

TEST(GeneticAlgorithm, GrayGenesConvergeOnTheSphereWithoutHammingCliffs) {
  const OptimizationProblem problem{testing::cube(3, -5.0, 5.0),
                                    testing::batch_of(testing::shifted_sphere), nullptr};
  GaConfig config;
  config.gray_code = true;
  for (uint64_t seed = 1; seed <= 10; ++seed) {
    EXPECT_LT(run_ga(problem, seed, config).best_fitness, 5e-3) << "seed " << seed;
  }
}

TEST(GeneticAlgorithm, GrayGenesCrossThePlusMinusPiBoundaryOfAPeriodicDimension) {
  // Seeded at headings in [2, 3], the minimum at -pi + 0.2: with cyclic Gray
  // genes +pi - eps and -pi are one bit flip apart.
  const OptimizationProblem problem{testing::pose_box(), testing::batch_of(testing::heading_bowl),
                                    testing::seed_upper_headings};
  GaConfig config;
  config.gray_code = true;
  int crossed = 0;
  for (uint64_t seed = 1; seed <= 10; ++seed) {
    const OptimizationResult result = run_ga(problem, seed, config);
    if (testing::wrapped_distance(result.best[2], testing::kHeadingTarget) < 0.02) ++crossed;
  }
  EXPECT_GE(crossed, 9);
}

TEST(GeneticAlgorithm, FindsTheGlobalBasinOfRastrigin2D) {
  const OptimizationProblem problem{testing::cube(2, -5.12, 5.12),
                                    testing::batch_of(testing::rastrigin), nullptr};
  int found = 0;
  for (uint64_t seed = 1; seed <= 10; ++seed) {
    const double best = run_ga(problem, seed).best_fitness;
    if (best < 0.01) ++found;  // the nearest local minima are at ~1
  }
  EXPECT_GE(found, 9);
}

TEST(GeneticAlgorithm, ConvergesOnAckley3D) {
  const OptimizationProblem problem{testing::cube(3, -32.768, 32.768),
                                    testing::batch_of(testing::ackley), nullptr};
  int found = 0;
  for (uint64_t seed = 1; seed <= 10; ++seed) {
    const double best = run_ga(problem, seed).best_fitness;
    if (best < 0.1) ++found;  // the first local minima are at ~2.6
  }
  EXPECT_GE(found, 8);
}

TEST(GeneticAlgorithm, FindsAHeadingMinimumStraddlingPlusMinusPi) {
  // The heading valley spans both ends of [-pi, pi); its bottom is at pi - 0.01.
  const double target = std::numbers::pi - 0.01;
  const OptimizationProblem problem{
      testing::pose_box(), testing::batch_of([](const Eigen::Ref<const Eigen::VectorXd>& x) {
        return (x[0] - 1.0) * (x[0] - 1.0) + (x[1] - 2.0) * (x[1] - 2.0) +
               (1.0 - std::cos(x[2] - (std::numbers::pi - 0.01)));
      }),
      nullptr};
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    const OptimizationResult result = run_ga(problem, seed);
    EXPECT_LT(testing::wrapped_distance(result.best[2], target), 0.05) << "seed " << seed;
    EXPECT_TRUE(testing::inside(problem.box, result.final_population));
  }
}

class GeneGrid : public ::testing::TestWithParam<bool> {};

TEST_P(GeneGrid, ScoresOnlyPositionsOnTheGeneGrid) {
  GaConfig config;
  config.bits_per_gene = 4;  // 16 levels per dimension
  config.gray_code = GetParam();
  auto log = std::make_shared<EvaluationLog>();
  const SearchBox box = testing::pose_box();
  const OptimizationProblem problem{box, testing::batch_of(testing::heading_bowl, log), nullptr};
  (void)run_ga(problem, 6, config);
  for (const auto& batch : log->batches) {
    for (Eigen::Index i = 0; i < batch.cols(); ++i) {
      for (int d = 0; d < 3; ++d) {
        // Non-periodic: 15 steps over [lower, upper]; periodic: 16 steps over [lower, upper).
        const double steps = d == 2 ? 16.0 : 15.0;
        const double level = (batch(d, i) - box.lower[d]) / (box.upper[d] - box.lower[d]) * steps;
        ASSERT_NEAR(level, std::round(level), 1e-9) << "dimension " << d;
        ASSERT_GE(level, -1e-9);
        ASSERT_LE(level, 15.0 + 1e-9)
            << "periodic level 16 would be upper, the same angle as lower";
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(PlainAndGray, GeneGrid, ::testing::Bool());

TEST(GeneticAlgorithm, EvaluatesOnlyTheOffspringEachGeneration) {
  GaConfig config;
  config.elites = 4;
  auto log = std::make_shared<EvaluationLog>();
  const OptimizationProblem problem{testing::cube(3, -5.0, 5.0),
                                    testing::batch_of(testing::shifted_sphere, log), nullptr};
  const OptimizationResult result = run_ga(problem, 8, config);
  EXPECT_EQ(result.evaluations, 70 + 100 * 66);
  ASSERT_EQ(log->batches.size(), 101u);
  EXPECT_EQ(log->batches[1].cols(), 66);
  // The 4 elites of the final population are its 4 best.
  std::vector<double> sorted(result.final_fitness.data(), result.final_fitness.data() + 70);
  std::sort(sorted.begin(), sorted.end());
  EXPECT_DOUBLE_EQ(sorted.front(), result.best_fitness);
}

TEST(GeneticAlgorithm, WithoutCrossoverOrMutationOnlyCopiesSelectedParents) {
  GaConfig config;
  config.crossover_rate = 0.0;
  config.initial_mutation_rate = config.min_mutation_rate = config.max_mutation_rate = 0.0;
  auto log = std::make_shared<EvaluationLog>();
  const OptimizationProblem problem{testing::cube(2, -5.12, 5.12),
                                    testing::batch_of(testing::rastrigin, log), nullptr};
  (void)run_ga(problem, 4, config);
  // Every individual ever scored is a copy of one in the initial population.
  const Eigen::MatrixXd& initial = log->batches.front();
  for (const auto& batch : log->batches) {
    for (Eigen::Index i = 0; i < batch.cols(); ++i) {
      bool found = false;
      for (Eigen::Index j = 0; j < initial.cols() && !found; ++j)
        found = batch.col(i) == initial.col(j);
      ASSERT_TRUE(found);
    }
  }
}

}  // namespace
}  // namespace psoloc
