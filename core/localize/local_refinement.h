#pragma once

// Local refinement of a pose on Eq. (3): a compass (pattern) search over x, y and
// theta with a shrinking step. PSO finds the basin; this polishes the last few
// millimetres the swarm's velocity noise leaves, at 6 evaluations per iteration.

#include <cstdint>

#include "core/fitness/fitness.h"
#include "core/localize/hypotheses.h"
#include "core/localize/localizer_config.h"
#include "core/localize/motion_prior.h"

namespace psoloc {

// Returns the refined pose and its fitness; adds the evaluations used. With a
// prior, the objective (and the returned fitness) is Eq. (3) + prior->penalty.
Hypothesis refine_pose(const ScanFitness& fitness, const Hypothesis& start,
                       const RefinementConfig& config, int64_t* evaluations,
                       const MotionPrior* prior = nullptr);

}  // namespace psoloc
