#include "core/optimize/optimizer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/optimize/optimizer_config.h"
#include "tests/core/optimize/optimizer_test_problems.h"

namespace psoloc {
namespace {

using testing::EvaluationLog;
using ::testing::HasSubstr;

constexpr double kPi = std::numbers::pi;

TEST(WrapPeriodic, MapsIntoHalfOpenRange) {
  EXPECT_DOUBLE_EQ(wrap_periodic(0.5, -kPi, kPi), 0.5);
  EXPECT_DOUBLE_EQ(wrap_periodic(kPi, -kPi, kPi), -kPi);
  EXPECT_DOUBLE_EQ(wrap_periodic(-kPi, -kPi, kPi), -kPi);
  EXPECT_NEAR(wrap_periodic(kPi + 0.1, -kPi, kPi), -kPi + 0.1, 1e-12);
  EXPECT_NEAR(wrap_periodic(-kPi - 0.1, -kPi, kPi), kPi - 0.1, 1e-12);
  EXPECT_NEAR(wrap_periodic(7.0 * kPi + 0.3, -kPi, kPi), -kPi + 0.3, 1e-9);
  EXPECT_NEAR(wrap_periodic(-25.0, 0.0, 10.0), 5.0, 1e-12);
  // Just below lo: lo + (w - tiny) rounds to hi, which must come back as lo.
  const double below = std::nextafter(-kPi, -4.0);
  const double wrapped = wrap_periodic(below, -kPi, kPi);
  EXPECT_GE(wrapped, -kPi);
  EXPECT_LT(wrapped, kPi);
}

TEST(WrapPeriodic, PassesNonFiniteThrough) {
  EXPECT_TRUE(std::isnan(wrap_periodic(std::numeric_limits<double>::quiet_NaN(), -kPi, kPi)));
  EXPECT_TRUE(std::isinf(wrap_periodic(std::numeric_limits<double>::infinity(), -kPi, kPi)));
}

TEST(ValidateSearchBox, NamesTheBadField) {
  SearchBox box = testing::pose_box();
  EXPECT_TRUE(validate(box).ok());
  box.upper[2] = box.lower[2];
  EXPECT_THAT(validate(box).error(), HasSubstr("box.upper[2]"));
  box = testing::pose_box();
  box.periodic.pop_back();
  EXPECT_THAT(validate(box).error(), HasSubstr("box.periodic"));
  box = testing::pose_box();
  box.lower[0] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THAT(validate(box).error(), HasSubstr("box.lower[0]"));
  EXPECT_THAT(validate(SearchBox{}).error(), HasSubstr("box.lower is empty"));
  EXPECT_THAT(validate(OptimizationProblem{testing::pose_box(), nullptr, nullptr}).error(),
              HasSubstr("objective"));
}

TEST(OptimizerKind, ParsesAndPrintsEveryKind) {
  for (OptimizerKind kind :
       {OptimizerKind::kPso, OptimizerKind::kGa, OptimizerKind::kGeo, OptimizerKind::kOdometry}) {
    const auto parsed = parse_optimizer_kind(to_string(kind));
    ASSERT_TRUE(parsed.ok()) << to_string(kind);
    EXPECT_EQ(*parsed, kind);
  }
  EXPECT_EQ(*parse_optimizer_kind("PSO"), OptimizerKind::kPso);
  const auto bad = parse_optimizer_kind("simplex");
  ASSERT_FALSE(bad.ok());
  EXPECT_THAT(bad.error(), HasSubstr("simplex"));
}

TEST(MakeOptimizer, BuildsEachSearchAndRejectsOdometryAndBadConfigs) {
  OptimizerConfig config;
  for (OptimizerKind kind : {OptimizerKind::kPso, OptimizerKind::kGa, OptimizerKind::kGeo}) {
    config.kind = kind;
    auto optimizer = make_optimizer(config);
    ASSERT_TRUE(optimizer.ok()) << optimizer.error();
    EXPECT_EQ((*optimizer)->name(), to_string(kind));
  }
  config.kind = OptimizerKind::kOdometry;
  EXPECT_FALSE(make_optimizer(config).ok());

  config.kind = OptimizerKind::kPso;
  config.pso.population = 0;
  const auto bad = make_optimizer(config);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error(), "optimizer.pso.population is 0, must be >= 2");

  config = OptimizerConfig{};
  config.kind = OptimizerKind::kGa;
  config.ga.elites = 70;
  EXPECT_THAT(make_optimizer(config).error(), HasSubstr("optimizer.ga.elites"));
  config = OptimizerConfig{};
  config.kind = OptimizerKind::kGeo;
  config.geo.cruise_propensity_final = -1.0;
  EXPECT_THAT(make_optimizer(config).error(), HasSubstr("optimizer.geo.cruise_propensity_final"));
  config = OptimizerConfig{};
  config.stopping.max_iterations = 0;
  EXPECT_THAT(make_optimizer(config).error(), HasSubstr("optimizer.stopping.max_iterations"));
}

// Behaviour every optimizer shares, checked on each of them.
class EveryOptimizer : public ::testing::TestWithParam<OptimizerKind> {
 protected:
  std::unique_ptr<Optimizer> make(const StoppingCriteria& stopping = {}) const {
    OptimizerConfig config;
    config.kind = GetParam();
    config.stopping = stopping;
    auto optimizer = make_optimizer(config);
    EXPECT_TRUE(optimizer.ok());
    return std::move(optimizer).value();
  }
};

TEST_P(EveryOptimizer, SameSeedSameRunOtherSeedOtherRun) {
  const auto optimizer = make();
  const OptimizationProblem problem{testing::pose_box(), testing::batch_of(testing::heading_bowl),
                                    nullptr};
  const OptimizationResult a = optimizer->minimize(problem, 7);
  const OptimizationResult b = optimizer->minimize(problem, 7);
  const OptimizationResult c = optimizer->minimize(problem, 8);
  EXPECT_EQ(a.best, b.best);
  EXPECT_EQ(a.best_fitness, b.best_fitness);
  EXPECT_EQ(a.convergence, b.convergence);
  EXPECT_EQ(a.final_population, b.final_population);
  EXPECT_EQ(a.memory, b.memory);
  EXPECT_EQ(a.evaluations, b.evaluations);
  EXPECT_NE(a.final_population, c.final_population);
  EXPECT_NE(a.convergence, c.convergence);
}

TEST_P(EveryOptimizer, EvaluatesOnlyInsideTheBoxAndCountsEveryEvaluation) {
  const auto optimizer = make();
  auto log = std::make_shared<EvaluationLog>();
  // The minimum lies on the box corner, so the population keeps pressing on the bounds.
  SearchBox box = testing::cube(3, 2.0, 6.0);
  box.periodic[2] = true;
  const OptimizationProblem problem{box, testing::batch_of(testing::shifted_sphere, log), nullptr};
  const OptimizationResult result = optimizer->minimize(problem, 3);

  EXPECT_EQ(result.iterations, 100);
  EXPECT_EQ(static_cast<int>(log->batches.size()), result.iterations + 1)
      << "one batch call per iteration";
  EXPECT_EQ(result.evaluations, log->total_columns());
  for (const auto& batch : log->batches) ASSERT_TRUE(testing::inside(box, batch));
  EXPECT_TRUE(testing::inside(box, result.final_population));
  EXPECT_TRUE(testing::inside(box, result.memory));
  EXPECT_NEAR(result.best[0], 2.0, 0.05);
  EXPECT_NEAR(result.best[1], 2.0, 0.05);
}

TEST_P(EveryOptimizer, FillsEveryResultFieldConsistently) {
  const auto optimizer = make();
  const OptimizationProblem problem{testing::cube(3, -5.0, 5.0),
                                    testing::batch_of(testing::shifted_sphere), nullptr};
  const OptimizationResult result = optimizer->minimize(problem, 11);
  const Eigen::Index n = 70;
  ASSERT_EQ(result.best.size(), 3);
  ASSERT_EQ(result.final_population.rows(), 3);
  ASSERT_EQ(result.final_population.cols(), n);
  ASSERT_EQ(result.final_fitness.size(), n);
  ASSERT_EQ(result.memory.cols(), n);
  ASSERT_EQ(result.memory_fitness.size(), n);
  ASSERT_EQ(static_cast<int>(result.convergence.size()), result.iterations);
  EXPECT_DOUBLE_EQ(testing::shifted_sphere(result.best), result.best_fitness);
  EXPECT_DOUBLE_EQ(result.memory_fitness.minCoeff(), result.best_fitness);
  EXPECT_DOUBLE_EQ(result.convergence.back(), result.best_fitness);
  EXPECT_TRUE(std::is_sorted(result.convergence.rbegin(), result.convergence.rend()))
      << "best never worsens";
  for (Eigen::Index i = 0; i < n; ++i) {
    EXPECT_DOUBLE_EQ(testing::shifted_sphere(result.memory.col(i)), result.memory_fitness[i]);
    EXPECT_DOUBLE_EQ(testing::shifted_sphere(result.final_population.col(i)),
                     result.final_fitness[i]);
  }
}

TEST_P(EveryOptimizer, StopsEarlyWhenTheBestStalls) {
  const OptimizationProblem problem{testing::cube(3, -5.0, 5.0),
                                    testing::batch_of(testing::shifted_sphere), nullptr};
  const OptimizationResult full = make()->minimize(problem, 5);
  constexpr int kStall = 8;
  constexpr double kTolerance = 1e-3;
  const StoppingCriteria early{
      .max_iterations = 100, .stall_iterations = kStall, .stall_tolerance = kTolerance};
  const OptimizationResult stopped = make(early)->minimize(problem, 5);
  EXPECT_EQ(full.iterations, 100);
  EXPECT_LT(stopped.iterations, 100);
  EXPECT_LT(stopped.evaluations, full.evaluations);
  ASSERT_GE(stopped.iterations, kStall);
  ASSERT_EQ(static_cast<int>(stopped.convergence.size()), stopped.iterations);
  // It is the same run as the full one up to the stop...
  EXPECT_EQ(
      std::vector<double>(full.convergence.begin(), full.convergence.begin() + stopped.iterations),
      stopped.convergence);
  // ...the last kStall iterations improved by less than the tolerance...
  const auto& c = stopped.convergence;
  const double before_stall = c.size() > kStall ? c[c.size() - kStall - 1] : c.front();
  EXPECT_GT(c.back(), before_stall - kTolerance);
  // ...and the full run did keep improving afterwards (else the test shows nothing).
  EXPECT_LT(full.best_fitness, stopped.best_fitness);
}

TEST_P(EveryOptimizer, UsesTheInitialSampler) {
  auto log = std::make_shared<EvaluationLog>();
  const OptimizationProblem problem{testing::pose_box(),
                                    testing::batch_of(testing::heading_bowl, log),
                                    testing::seed_upper_headings};
  (void)make(StoppingCriteria{.max_iterations = 1})->minimize(problem, 2);
  ASSERT_FALSE(log->batches.empty());
  const Eigen::MatrixXd& initial = log->batches.front();
  EXPECT_GE(initial.row(2).minCoeff(), 2.0 - 1e-3);  // GA quantizes to its 16-bit grid
  EXPECT_LE(initial.row(2).maxCoeff(), 3.0 + 1e-3);
}

TEST_P(EveryOptimizer, RefusesAnInvalidProblemWithoutEvaluating) {
  auto log = std::make_shared<EvaluationLog>();
  SearchBox box = testing::cube(3, -1.0, 1.0);
  box.upper[1] = -2.0;
  const OptimizationResult result = make()->minimize(
      OptimizationProblem{box, testing::batch_of(testing::shifted_sphere, log), nullptr}, 1);
  EXPECT_TRUE(log->batches.empty());
  EXPECT_EQ(result.evaluations, 0);
  EXPECT_EQ(result.iterations, 0);
  EXPECT_TRUE(std::isinf(result.best_fitness));
}

INSTANTIATE_TEST_SUITE_P(Kinds, EveryOptimizer,
                         ::testing::Values(OptimizerKind::kPso, OptimizerKind::kGa,
                                           OptimizerKind::kGeo),
                         [](const ::testing::TestParamInfo<OptimizerKind>& kind) {
                           return to_string(kind.param);
                         });

// The optimizers whose individuals move through the space (PSO, GEO) must take
// the short way across +-pi. (The GA's binary genes put -pi + 0.2 and +pi far
// apart in Hamming distance; test_genetic_algorithm checks its periodic decoding.)
class MovingOptimizer : public EveryOptimizer {};

TEST_P(MovingOptimizer, CrossesThePlusMinusPiBoundaryToAHeadingMinimum) {
  // Every individual starts at headings in [2, 3]; the minimum is at -pi + 0.2,
  // 0.5 rad away the short way across +pi. Clamping at +pi would leave 0.2 rad.
  const OptimizationProblem problem{testing::pose_box(), testing::batch_of(testing::heading_bowl),
                                    testing::seed_upper_headings};
  const OptimizationResult result = make()->minimize(problem, 21);
  EXPECT_LT(testing::wrapped_distance(result.best[2], testing::kHeadingTarget), 0.02);
  EXPECT_NEAR(result.best[0], 1.0, 0.02);
  EXPECT_NEAR(result.best[1], 2.0, 0.02);
  EXPECT_TRUE(testing::inside(problem.box, result.memory));
}

INSTANTIATE_TEST_SUITE_P(Kinds, MovingOptimizer,
                         ::testing::Values(OptimizerKind::kPso, OptimizerKind::kGeo),
                         [](const ::testing::TestParamInfo<OptimizerKind>& kind) {
                           return to_string(kind.param);
                         });

}  // namespace
}  // namespace psoloc
