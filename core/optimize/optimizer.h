#pragma once

// Optimizer: a minimizer over a D-dimensional box, some of whose dimensions are
// periodic (the heading). PSO (Algorithm 1), the adaptive elitist GA (section 2.2.2)
// and GEO (Algorithm 3) implement it; each is a row of the paper's Table 5.
// Every run takes a seed, and the same seed gives the same result.

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/common/random.h"
#include "core/common/result.h"

namespace psoloc {

struct SearchBox {
  Eigen::VectorXd lower;       // per dimension
  Eigen::VectorXd upper;       // per dimension, > lower
  std::vector<bool> periodic;  // per dimension: wraps from upper back to lower
  int dimensions() const { return static_cast<int>(lower.size()); }
};

// Scores a whole population at once: positions is D x N, fitness has N entries.
using BatchObjective = std::function<void(const Eigen::Ref<const Eigen::MatrixXd>& positions,
                                          std::span<double> fitness)>;
// Draws one initial position (D entries) inside the box, e.g. only in free space.
using InitialSampler = std::function<void(Rng& rng, Eigen::Ref<Eigen::VectorXd> position)>;

struct OptimizationProblem {
  SearchBox box;
  BatchObjective objective;
  InitialSampler sample_initial;  // optional: uniform in the box when empty
};

struct OptimizationResult {
  Eigen::VectorXd best;  // D entries
  double best_fitness = 0.0;
  int64_t evaluations = 0;           // objective evaluations (per individual)
  int iterations = 0;                // iterations or generations run
  std::vector<double> convergence;   // best fitness after each iteration (Fig. 12)
  Eigen::MatrixXd final_population;  // D x N, for rendering the swarm
  Eigen::VectorXd final_fitness;     // N entries
  // The best positions the population remembers (personal bests, memories or
  // individuals), D x N, with their fitness: the candidates multi-hypothesis ALM checks.
  Eigen::MatrixXd memory;
  Eigen::VectorXd memory_fitness;
};

struct StoppingCriteria {
  int max_iterations = 100;  // Ni (Table 1)
  // Early stopping: stop when the best fitness improved by less than
  // `stall_tolerance` for `stall_iterations` iterations (0 = never).
  int stall_iterations = 0;
  double stall_tolerance = 1e-6;

  bool operator==(const StoppingCriteria&) const = default;
};

class Optimizer {
 public:
  virtual ~Optimizer() = default;
  virtual std::string name() const = 0;
  virtual OptimizationResult minimize(const OptimizationProblem& problem, uint64_t seed) const = 0;
};

// Wraps a value into [lo, hi) for periodic dimensions (hi > lo). Non-finite
// values come back unchanged.
double wrap_periodic(double value, double lo, double hi);

// Checks sizes, finite bounds with upper > lower, and that the objective is set.
// The message names the field, e.g. "box.upper[2] (3.1) must be > box.lower[2] (3.2)".
// minimize() runs these checks too: on failure it logs the error and returns a
// result with no evaluations, an empty `best` and best_fitness = +inf.
Status validate(const SearchBox& box);
Status validate(const OptimizationProblem& problem);

}  // namespace psoloc
