#pragma once

// Adaptive elitist-enhanced genetic algorithm (section 2.2.2, Algorithm 2):
// binary genes, roulette-wheel selection, single-point crossover, bit-flip
// mutation whose rate adapts by Eq. (1), and elitism.

#include <span>
#include <string>

#include "core/optimize/optimizer.h"
#include "core/optimize/optimizer_config.h"

namespace psoloc {

// Eq. (1). `generation_means` holds the mean fitness of all evaluations of each
// generation so far, oldest first (generation 0 = the initial population). With
// g = generation_means.size(), the rate is multiplied by mutation_factor when
// avg(g-3 .. g-1) >= avg(g-6 .. g-4) (no progress: fitness is minimized) and
// divided by it otherwise, then clamped to [min_mutation_rate, max_mutation_rate].
// With fewer than 6 generations the rate is returned unchanged.
double adapt_mutation_rate(double mutation_rate, std::span<const double> generation_means,
                           const GaConfig& config);

// One generation: NP - E offspring are bred from roulette-selected parents of the
// current population and scored in one batch call; the E best individuals carry
// over and the offspring replace the rest. Each dimension is a gene of
// bits_per_gene bits mapped linearly onto the box. Plain binary genes (the
// default, as in the paper) have Hamming cliffs: a population sitting at 0111..1
// of a dimension rarely reaches 1000..0 next to it (see GaConfig::gray_code).
class GeneticAlgorithm final : public Optimizer {
 public:
  GeneticAlgorithm(const GaConfig& config, const StoppingCriteria& stopping)
      : config_(config), stopping_(stopping) {}

  std::string name() const override { return "ga"; }
  // memory / memory_fitness are the final population (the GA keeps no other memory).
  OptimizationResult minimize(const OptimizationProblem& problem, uint64_t seed) const override;

 private:
  GaConfig config_;
  StoppingCriteria stopping_;
};

}  // namespace psoloc
