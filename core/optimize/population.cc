#include "core/optimize/population.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/optimize/optimizer_config.h"

namespace psoloc {

BoxGeometry::BoxGeometry(const SearchBox& box)
    : lower_(box.lower),
      upper_(box.upper),
      width_(box.upper - box.lower),
      periodic_(box.periodic.size()) {
  for (size_t d = 0; d < box.periodic.size(); ++d) periodic_[d] = box.periodic[d] ? 1 : 0;
  periodic_.resize(static_cast<size_t>(lower_.size()), 0);
}

void BoxGeometry::confine(Eigen::Ref<Eigen::VectorXd> position) const {
  bool clamped = false;
  for (int d = 0; d < dimensions(); ++d) position[d] = confine(d, position[d], clamped);
}

void sample_initial_population(const OptimizationProblem& problem, const BoxGeometry& box, Rng& rng,
                               Eigen::MatrixXd& positions) {
  for (Eigen::Index i = 0; i < positions.cols(); ++i) {
    if (problem.sample_initial) {
      problem.sample_initial(rng, positions.col(i));
      box.confine(positions.col(i));
    } else {
      for (int d = 0; d < box.dimensions(); ++d)
        positions(d, i) = rng.uniform(box.lower(d), box.upper(d));
    }
  }
}

int argmin(const Eigen::Ref<const Eigen::VectorXd>& values) {
  int best = 0;
  double best_value = std::numeric_limits<double>::quiet_NaN();
  for (Eigen::Index i = 0; i < values.size(); ++i) {
    if (std::isnan(best_value) ? !std::isnan(values[i]) : values[i] < best_value) {
      best = static_cast<int>(i);
      best_value = values[i];
    }
  }
  return best;
}

bool StallDetector::should_stop(double best) {
  if (stopping_.stall_iterations <= 0) return false;
  if (best < reference_ - stopping_.stall_tolerance ||
      (!std::isfinite(reference_) && std::isfinite(best))) {
    reference_ = best;
    stalled_ = 0;
    return false;
  }
  return ++stalled_ >= stopping_.stall_iterations;
}

bool check_run_inputs(std::string_view optimizer, const OptimizationProblem& problem,
                      const StoppingCriteria& stopping, const Status& config_status) {
  for (const Status& status : {validate(problem), validate(stopping), config_status}) {
    if (!status.ok()) {
      spdlog::error("{}: not run: {}", optimizer, status.error());
      return false;
    }
  }
  return true;
}

OptimizationResult invalid_result() {
  OptimizationResult result;
  result.best_fitness = std::numeric_limits<double>::infinity();
  return result;
}

}  // namespace psoloc
