#include "core/optimize/particle_swarm.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/core/optimize/optimizer_test_problems.h"

namespace psoloc {
namespace {

using testing::EvaluationLog;

OptimizationResult run_pso(const OptimizationProblem& problem, uint64_t seed,
                           const PsoConfig& config = {}) {
  return ParticleSwarm(config, StoppingCriteria{}).minimize(problem, seed);
}

TEST(ParticleSwarm, ConvergesOnAShiftedSphere) {
  const OptimizationProblem problem{testing::cube(3, -5.0, 5.0),
                                    testing::batch_of(testing::shifted_sphere), nullptr};
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    const OptimizationResult result = run_pso(problem, seed);
    // Table 1's coefficients sum to 4, so the swarm stays lively and the velocity
    // clamp sets the pace: ~1e-6 after 100 iterations. Random search with the
    // same 7070 evaluations gets ~0.1.
    EXPECT_LT(result.best_fitness, 1e-4) << "seed " << seed;
    EXPECT_EQ(result.evaluations, 70 * 101);
  }
}

TEST(ParticleSwarm, FindsTheGlobalBasinOfRastrigin2D) {
  const OptimizationProblem problem{testing::cube(2, -5.12, 5.12),
                                    testing::batch_of(testing::rastrigin), nullptr};
  int found = 0;
  for (uint64_t seed = 1; seed <= 10; ++seed) {
    const OptimizationResult result = run_pso(problem, seed);
    if (result.best_fitness < 1e-3) ++found;
  }
  EXPECT_GE(found, 8);
}

TEST(ParticleSwarm, ConvergesOnAckley3D) {
  const OptimizationProblem problem{testing::cube(3, -32.768, 32.768),
                                    testing::batch_of(testing::ackley), nullptr};
  int found = 0;
  for (uint64_t seed = 1; seed <= 10; ++seed) {
    const OptimizationResult result = run_pso(problem, seed);
    if (result.best_fitness < 0.1) ++found;  // the first local minima are at ~2.6
  }
  EXPECT_GE(found, 8);
}

TEST(ParticleSwarm, NeighbourhoodRadiusFromZeroToTheWholeRingConverges) {
  const OptimizationProblem problem{testing::cube(3, -5.0, 5.0),
                                    testing::batch_of(testing::shifted_sphere), nullptr};
  for (int radius : {0, 1, 3, 35, 1000}) {
    PsoConfig config;
    config.neighborhood_radius = radius;
    const double best = run_pso(problem, 4, config).best_fitness;
    EXPECT_LT(best, 1e-4) << "radius " << radius;
  }
}

TEST(ParticleSwarm, ClampsEachVelocityComponentToTheConfiguredFractionOfTheWidth) {
  PsoConfig config;
  config.max_velocity_fraction = 0.01;
  auto log = std::make_shared<EvaluationLog>();
  const SearchBox box = testing::pose_box();
  const OptimizationProblem problem{box, testing::batch_of(testing::heading_bowl, log), nullptr};
  (void)run_pso(problem, 9, config);
  ASSERT_EQ(log->batches.size(), 101u);
  double largest_step_fraction = 0.0;
  for (size_t k = 1; k < log->batches.size(); ++k) {
    for (Eigen::Index i = 0; i < 70; ++i) {
      for (int d = 0; d < 3; ++d) {
        const double before = log->batches[k - 1](d, i);
        const double after = log->batches[k](d, i);
        const double step =
            d == 2 ? testing::wrapped_distance(after, before) : std::abs(after - before);
        largest_step_fraction =
            std::max(largest_step_fraction, step / (box.upper[d] - box.lower[d]));
      }
    }
  }
  EXPECT_LE(largest_step_fraction, 0.01 + 1e-12);
  EXPECT_GT(largest_step_fraction, 0.009)
      << "the clamp should be reached, or the test checks nothing";
}

TEST(ParticleSwarm, PersonalBestsAreTheBestEachParticleVisited) {
  auto log = std::make_shared<EvaluationLog>();
  const OptimizationProblem problem{testing::cube(2, -5.12, 5.12),
                                    testing::batch_of(testing::rastrigin, log), nullptr};
  const OptimizationResult result = run_pso(problem, 2);
  for (Eigen::Index i = 0; i < 70; ++i) {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& batch : log->batches) best = std::min(best, testing::rastrigin(batch.col(i)));
    EXPECT_DOUBLE_EQ(result.memory_fitness[i], best) << "particle " << i;
  }
}

}  // namespace
}  // namespace psoloc
