#pragma once

// Shared machinery of the population-based optimizers (PSO, GA, GEO): box
// geometry with periodic dimensions, initial seeding, stall detection and the
// batch-evaluation call. Internal to core/optimize; not part of the public API.

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <string_view>
#include <vector>

#include "core/common/random.h"
#include "core/common/result.h"
#include "core/optimize/optimizer.h"

namespace psoloc {

// The search box with its widths precomputed, for the per-coordinate hot loops.
class BoxGeometry {
 public:
  explicit BoxGeometry(const SearchBox& box);

  int dimensions() const { return static_cast<int>(lower_.size()); }
  double lower(int d) const { return lower_[d]; }
  double upper(int d) const { return upper_[d]; }
  double width(int d) const { return width_[d]; }
  bool periodic(int d) const { return periodic_[static_cast<size_t>(d)] != 0; }

  // to - from; for periodic dimensions the shortest way round, in [-w/2, w/2).
  double difference(int d, double to, double from) const {
    double delta = to - from;
    if (!periodic(d)) return delta;
    const double w = width_[d];
    // Both ends in the box give |delta| < w: one add or subtract, no floor (a libm
    // call without SSE4.1, 2 % of a PSO run in callgrind).
    if (delta >= 0.5 * w) {
      delta -= w;
    } else if (delta < -0.5 * w) {
      delta += w;
    } else {
      return delta;
    }
    if (delta >= 0.5 * w || delta < -0.5 * w) delta -= w * std::floor(delta / w + 0.5);
    return delta;
  }
  // Brings a coordinate back into the box: wraps periodic dimensions, clamps the
  // others. `clamped` is set when a non-periodic coordinate hit a bound. Inline:
  // it runs once per coordinate per iteration.
  double confine(int d, double value, bool& clamped) const {
    clamped = false;
    if (value >= lower_[d] && value < upper_[d]) return value;
    if (periodic(d)) {
      // A step of at most one width past a bound wraps with one add or subtract.
      const double once = value >= upper_[d] ? value - width_[d] : value + width_[d];
      if (once >= lower_[d] && once < upper_[d]) return once;
      return wrap_periodic(value, lower_[d], upper_[d]);
    }
    if (value > upper_[d]) {
      clamped = true;
      return upper_[d];
    }
    if (value < lower_[d]) {
      clamped = true;
      return lower_[d];
    }
    return value;  // == upper, or NaN
  }
  // Confines every coordinate of a position (D entries).
  void confine(Eigen::Ref<Eigen::VectorXd> position) const;

 private:
  Eigen::VectorXd lower_;
  Eigen::VectorXd upper_;
  Eigen::VectorXd width_;
  std::vector<char> periodic_;
};

// Fills the D x N matrix with initial positions: the problem's sampler when set
// (its draws are confined to the box), else uniform in the box.
void sample_initial_population(const OptimizationProblem& problem, const BoxGeometry& box, Rng& rng,
                               Eigen::MatrixXd& positions);

// Scores all columns of `positions` in one objective call. A NaN fitness is
// stored as +inf, so that plain `<` orders every fitness in the optimizers.
inline void evaluate_batch(const OptimizationProblem& problem,
                           const Eigen::Ref<const Eigen::MatrixXd>& positions, double* fitness) {
  problem.objective(positions, std::span<double>(fitness, static_cast<size_t>(positions.cols())));
  for (Eigen::Index i = 0; i < positions.cols(); ++i) {
    if (std::isnan(fitness[i])) fitness[i] = std::numeric_limits<double>::infinity();
  }
}

// Minimization order (fitness is never NaN after evaluate_batch).
inline bool better(double candidate, double incumbent) { return candidate < incumbent; }

// Index of the smallest entry; NaN never wins (index 0 if all are NaN).
int argmin(const Eigen::Ref<const Eigen::VectorXd>& values);

// StoppingCriteria's early stop: the best must improve by at least
// `stall_tolerance` on the best at the last such improvement within
// `stall_iterations` iterations.
class StallDetector {
 public:
  StallDetector(const StoppingCriteria& stopping, double initial_best)
      : stopping_(stopping), reference_(initial_best) {}
  // Called with the best fitness after each iteration; true = stop now.
  bool should_stop(double best);

 private:
  StoppingCriteria stopping_;
  double reference_;
  int stalled_ = 0;
};

// Checks the problem, the stopping criteria and the optimizer's own config
// status. On failure logs the error (naming `optimizer`) and returns false; the
// caller then returns invalid_result().
bool check_run_inputs(std::string_view optimizer, const OptimizationProblem& problem,
                      const StoppingCriteria& stopping, const Status& config_status);
// The result of a run that could not start: no evaluations, best_fitness = +inf.
OptimizationResult invalid_result();

}  // namespace psoloc
