#include "core/optimize/particle_swarm.h"

#include <algorithm>
#include <vector>

#include "core/optimize/population.h"

namespace psoloc {
namespace {

// For each particle the index of the best personal best among ring neighbours
// i - radius .. i + radius (itself included). O(NP * (2 radius + 1)).
void update_neighbourhood_bests(const Eigen::VectorXd& personal_fitness, int radius,
                                std::vector<int>& best) {
  const int n = static_cast<int>(personal_fitness.size());
  if (2 * radius + 1 >= n) {  // the ring covers the whole swarm
    std::fill(best.begin(), best.end(), argmin(personal_fitness));
    return;
  }
  for (int i = 0; i < n; ++i) {
    int winner = i;
    for (int offset = -radius; offset <= radius; ++offset) {
      int j = i + offset;
      j += j < 0 ? n : (j >= n ? -n : 0);
      if (better(personal_fitness[j], personal_fitness[winner])) winner = j;
    }
    best[static_cast<size_t>(i)] = winner;
  }
}

// r1, r2, r3 of Algorithm 1 line 10 from one 64-bit draw, 21 bits each
// (resolution 4.8e-7, far finer than the coefficients matter). Three 53-bit
// draws per coordinate were a third of the run's instructions (callgrind).
struct UniformTriple {
  double r1, r2, r3;
};
UniformTriple uniform_triple(Rng& rng) {
  constexpr double kScale = 0x1.0p-21;
  constexpr uint64_t kMask = (uint64_t{1} << 21) - 1;
  const uint64_t bits = rng.next_u64();
  return {static_cast<double>(bits >> 43) * kScale,
          static_cast<double>((bits >> 22) & kMask) * kScale,
          static_cast<double>((bits >> 1) & kMask) * kScale};
}

}  // namespace

OptimizationResult ParticleSwarm::minimize(const OptimizationProblem& problem,
                                           uint64_t seed) const {
  if (!check_run_inputs(name(), problem, stopping_, validate(config_))) return invalid_result();

  const BoxGeometry box(problem.box);
  const int dims = box.dimensions();
  const int n = config_.population;
  Rng rng(seed);

  Eigen::VectorXd max_velocity(dims);
  for (int d = 0; d < dims; ++d) max_velocity[d] = config_.max_velocity_fraction * box.width(d);

  Eigen::MatrixXd position(dims, n);
  Eigen::MatrixXd velocity(dims, n);
  Eigen::VectorXd fitness(n);
  sample_initial_population(problem, box, rng, position);
  // Initial velocities uniform within the clamp, so that even the initial global
  // best moves in the first iteration.
  for (int i = 0; i < n; ++i) {
    for (int d = 0; d < dims; ++d) velocity(d, i) = rng.uniform(-max_velocity[d], max_velocity[d]);
  }
  evaluate_batch(problem, position, fitness.data());

  OptimizationResult result;
  result.evaluations = n;
  result.convergence.reserve(static_cast<size_t>(stopping_.max_iterations));
  Eigen::MatrixXd personal = position;
  Eigen::VectorXd personal_fitness = fitness;
  int global = argmin(personal_fitness);
  std::vector<int> neighbourhood(static_cast<size_t>(n));
  update_neighbourhood_bests(personal_fitness, config_.neighborhood_radius, neighbourhood);
  Eigen::VectorXd global_best = personal.col(global);

  StallDetector stall(stopping_, personal_fitness[global]);
  const double c0 = config_.inertia;
  const double c1 = config_.cognitive;
  const double c2 = config_.social;
  const double c3 = config_.neighborhood;
  for (int iteration = 0; iteration < stopping_.max_iterations; ++iteration) {
    for (int i = 0; i < n; ++i) {
      const int l = neighbourhood[static_cast<size_t>(i)];
      for (int d = 0; d < dims; ++d) {
        const double x = position(d, i);
        const auto [r1, r2, r3] = uniform_triple(rng);
        // Algorithm 1 line 10; differences take the short way round periodic dims.
        double v = c0 * velocity(d, i) + c1 * r1 * box.difference(d, personal(d, i), x) +
                   c2 * r2 * box.difference(d, global_best[d], x) +
                   c3 * r3 * box.difference(d, personal(d, l), x);
        v = std::clamp(v, -max_velocity[d], max_velocity[d]);
        // Standard x += v_new. (Algorithm 1 line 11 prints the old velocity v_t,
        // which would make the update of line 10 act one iteration late.)
        bool clamped = false;
        position(d, i) = box.confine(d, x + v, clamped);
        // Absorbing walls: a particle that hits a non-periodic bound stops there
        // in that dimension rather than pushing against it on later iterations.
        velocity(d, i) = clamped ? 0.0 : v;
      }
    }
    evaluate_batch(problem, position, fitness.data());
    result.evaluations += n;

    for (int i = 0; i < n; ++i) {
      if (better(fitness[i], personal_fitness[i])) {
        personal_fitness[i] = fitness[i];
        personal.col(i) = position.col(i);
        if (better(fitness[i], personal_fitness[global])) global = i;
      }
    }
    global_best = personal.col(global);
    update_neighbourhood_bests(personal_fitness, config_.neighborhood_radius, neighbourhood);

    ++result.iterations;
    result.convergence.push_back(personal_fitness[global]);
    if (stall.should_stop(personal_fitness[global])) break;
  }

  result.best = personal.col(global);
  result.best_fitness = personal_fitness[global];
  result.final_population = std::move(position);
  result.final_fitness = std::move(fitness);
  result.memory = std::move(personal);
  result.memory_fitness = std::move(personal_fitness);
  return result;
}

}  // namespace psoloc
