#pragma once

// Golden eagle optimizer (Algorithm 3; Mohammadi-Balani et al. 2021).

#include <string>

#include "core/optimize/optimizer.h"
#include "core/optimize/optimizer_config.h"

namespace psoloc {

// Population-wise GEO: every eagle takes a prey from the flock's memory (a random
// one-to-one assignment, as in the authors' reference code), moves by an attack
// step towards it plus a cruise step in the hyperplane orthogonal to the attack,
// and the moved eagles are scored in one batch call per iteration. Memories are
// replaced when the new position is better. O(NP * D) per iteration.
class GoldenEagle final : public Optimizer {
 public:
  GoldenEagle(const GeoConfig& config, const StoppingCriteria& stopping)
      : config_(config), stopping_(stopping) {}

  std::string name() const override { return "geo"; }
  // memory / memory_fitness are the eagles' memories.
  OptimizationResult minimize(const OptimizationProblem& problem, uint64_t seed) const override;

 private:
  GeoConfig config_;
  StoppingCriteria stopping_;
};

}  // namespace psoloc
