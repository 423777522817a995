#include "core/optimize/golden_eagle.h"

#include <cmath>
#include <numeric>
#include <utility>
#include <vector>

#include "core/optimize/population.h"

namespace psoloc {

OptimizationResult GoldenEagle::minimize(const OptimizationProblem& problem, uint64_t seed) const {
  if (!check_run_inputs(name(), problem, stopping_, validate(config_))) return invalid_result();

  const BoxGeometry box(problem.box);
  const int dims = box.dimensions();
  const int n = config_.population;
  Rng rng(seed);

  Eigen::MatrixXd position(dims, n);
  Eigen::VectorXd fitness(n);
  sample_initial_population(problem, box, rng, position);
  evaluate_batch(problem, position, fitness.data());  // lines 1-2
  Eigen::MatrixXd memory = position;                  // line 3
  Eigen::VectorXd memory_fitness = fitness;

  // Work buffers: the moved eagles' positions (scored together) and their indices.
  Eigen::MatrixXd moved(dims, n);
  Eigen::VectorXd moved_fitness(n);
  std::vector<int> moved_eagle(static_cast<size_t>(n));
  std::vector<int> prey(static_cast<size_t>(n));
  std::iota(prey.begin(), prey.end(), 0);
  Eigen::VectorXd attack(dims);
  Eigen::VectorXd cruise(dims);

  OptimizationResult result;
  result.evaluations = n;
  result.convergence.reserve(static_cast<size_t>(stopping_.max_iterations));
  int best = argmin(memory_fitness);
  StallDetector stall(stopping_, memory_fitness[best]);
  const int iterations = stopping_.max_iterations;
  for (int iteration = 0; iteration < iterations; ++iteration) {
    // Line 6: propensities run linearly from initial (first iteration) to final (last).
    const double progress =
        iterations > 1 ? static_cast<double>(iteration) / (iterations - 1) : 0.0;
    const double attack_propensity =
        config_.attack_propensity_initial +
        progress * (config_.attack_propensity_final - config_.attack_propensity_initial);
    const double cruise_propensity =
        config_.cruise_propensity_initial +
        progress * (config_.cruise_propensity_final - config_.cruise_propensity_initial);

    // Line 8: each memory is the prey of exactly one eagle (Fisher-Yates shuffle).
    for (int i = n - 1; i > 0; --i) {
      std::swap(prey[static_cast<size_t>(i)],
                prey[rng.uniform_index(static_cast<uint64_t>(i) + 1)]);
    }

    int moved_count = 0;
    for (int i = 0; i < n; ++i) {
      const int target = prey[static_cast<size_t>(i)];
      // Line 9: attack vector, the short way round periodic dimensions.
      int nonzero = 0;
      for (int d = 0; d < dims; ++d) {
        attack[d] = box.difference(d, memory(d, target), position(d, i));
        if (attack[d] != 0.0) ++nonzero;
      }
      if (nonzero == 0) continue;  // line 10: the eagle sits on its prey
      const double radius = attack.norm();

      // Line 11: cruise vector in the hyperplane A . C = 0: random components in
      // [-1, 1) for all dimensions but one (random, with A_d != 0), solved for that one.
      int pick = static_cast<int>(rng.uniform_index(static_cast<uint64_t>(nonzero)));
      int constrained = 0;
      for (int d = 0; d < dims; ++d) {
        if (attack[d] == 0.0) continue;
        if (pick-- == 0) {
          constrained = d;
          break;
        }
      }
      double dot = 0.0;
      for (int d = 0; d < dims; ++d) {
        if (d == constrained) continue;
        cruise[d] = rng.uniform(-1.0, 1.0);
        dot += attack[d] * cruise[d];
      }
      cruise[constrained] = -dot / attack[constrained];
      const double cruise_norm = cruise.norm();

      // Line 12: step = r1 pa A + r2 pc |A| C / |C|. The unit vectors of the GEO
      // paper are scaled by the distance to the prey, as in the authors' reference
      // code; with bare unit vectors the step would not shrink as the flock converges.
      const double attack_scale = rng.uniform() * attack_propensity;
      const double cruise_scale =
          cruise_norm > 0.0 ? rng.uniform() * cruise_propensity * radius / cruise_norm : 0.0;
      for (int d = 0; d < dims; ++d) {
        bool clamped = false;
        position(d, i) = box.confine(
            d, position(d, i) + attack_scale * attack[d] + cruise_scale * cruise[d], clamped);
      }
      moved.col(moved_count) = position.col(i);
      moved_eagle[static_cast<size_t>(moved_count)] = i;
      ++moved_count;
    }

    // Lines 14-17, for all moved eagles at once.
    if (moved_count > 0) {
      evaluate_batch(problem, moved.leftCols(moved_count), moved_fitness.data());
      result.evaluations += moved_count;
    }
    for (int k = 0; k < moved_count; ++k) {
      const int i = moved_eagle[static_cast<size_t>(k)];
      fitness[i] = moved_fitness[k];
      if (better(fitness[i], memory_fitness[i])) {
        memory_fitness[i] = fitness[i];
        memory.col(i) = position.col(i);
        if (better(fitness[i], memory_fitness[best])) best = i;
      }
    }

    ++result.iterations;
    result.convergence.push_back(memory_fitness[best]);
    if (stall.should_stop(memory_fitness[best])) break;
  }

  result.best = memory.col(best);
  result.best_fitness = memory_fitness[best];
  result.final_population = std::move(position);
  result.final_fitness = std::move(fitness);
  result.memory = std::move(memory);
  result.memory_fitness = std::move(memory_fitness);
  return result;
}

}  // namespace psoloc
