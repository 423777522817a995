#pragma once

// Particle swarm optimization with a ring-neighbourhood best (Algorithm 1).

#include <string>

#include "core/optimize/optimizer.h"
#include "core/optimize/optimizer_config.h"

namespace psoloc {

// Synchronous PSO: the whole swarm moves, then is scored in one batch call, then
// the personal, neighbourhood and global bests are updated. Per iteration
// O(NP * D) plus one objective call; no allocations inside the loop.
class ParticleSwarm final : public Optimizer {
 public:
  ParticleSwarm(const PsoConfig& config, const StoppingCriteria& stopping)
      : config_(config), stopping_(stopping) {}

  std::string name() const override { return "pso"; }
  // memory / memory_fitness are the personal bests.
  OptimizationResult minimize(const OptimizationProblem& problem, uint64_t seed) const override;

 private:
  PsoConfig config_;
  StoppingCriteria stopping_;
};

}  // namespace psoloc
