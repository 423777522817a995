#pragma once

// One building-scale global search for one scan (GlobalLocalizer calls it on the
// first scan and then every GlobalSearchConfig::search_every_scans scans):
//  1. free-space seeding: seed_samples random poses in the search space, scored;
//     the best `seeds` distinct ones (one per 0.5 m x 20 deg bin) are kept;
//  2. a ring-topology PSO (Algorithm 1 with c2 = 0) whose particles start as
//     copies_per_seed jittered copies of each seed, adjacent on the ring, so each
//     neighbourhood refines one basin instead of being pulled across the building;
//  3. the distinct minima of the swarm's personal bests (hypotheses.h), refined by
//     pattern search on the tracking fitness, best first.
// Cost: seed_samples + seeds * copies * (iterations + 1) + refinement evaluations.

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "core/fitness/fitness.h"
#include "core/localize/global_config.h"
#include "core/localize/hypotheses.h"
#include "core/map/search_space.h"
#include "core/optimize/optimizer.h"
#include "core/optimize/optimizer_config.h"

namespace psoloc {

struct GlobalSearchResult {
  std::vector<Hypothesis> hypotheses;  // best first (fitness of `refine_fitness`); may be empty
  int64_t evaluations = 0;
};

// Draws one candidate pose of step 1.
using PoseSampler = std::function<Pose2(Rng&)>;

// `search_fitness` scores the search (wide truncation, few beams); `refine_fitness`
// the final hypotheses. `pso` must be a ParticleSwarm-like optimizer whose population
// equals seeds * copies_per_seed (make_global_optimizer builds one). `sampler`, when
// given, replaces step 1's uniform free-space draws (a pose hint's region); its
// samples outside `space` are discarded.
GlobalSearchResult global_search(const ScanFitness& search_fitness,
                                 const ScanFitness& refine_fitness, const SearchSpace& space,
                                 const Optimizer& pso, const GlobalSearchConfig& config,
                                 uint64_t seed, const PoseSampler& sampler = nullptr);

// The swarm of step 2: `base`'s PSO coefficients with population seeds *
// copies_per_seed, `iterations` iterations, no early stopping and the velocity clamp
// max_velocity_m over the longer side of `space`.
Result<std::unique_ptr<Optimizer>> make_global_optimizer(const OptimizerConfig& base,
                                                         const GlobalSearchConfig& config,
                                                         const SearchSpace& space);

}  // namespace psoloc
