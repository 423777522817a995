#pragma once

// Distinct minima of one optimizer run, the candidates multi-hypothesis ALM checks
// before it disperses the swarm and reruns.

#include <vector>

#include "core/geometry/pose2.h"
#include "core/optimize/optimizer.h"

namespace psoloc {

struct Hypothesis {
  Pose2 pose;
  double fitness = 0.0;
};

// Up to `count` poses from the run's memory (personal bests / memories), best
// first, each at least `separation_m` or `separation_rad` away from every better
// one, and with fitness at most best + fitness_margin_m. The run's global best is
// always first. O(N log N + N * count).
std::vector<Hypothesis> distinct_minima(const OptimizationResult& run, int count,
                                        double separation_m, double separation_rad,
                                        double fitness_margin_m);

// Adds `found` to `pool` (best first): a hypothesis within separation_m and
// separation_rad of a pooled one is the same basin and only the better of the two
// is kept; then the pool is cut to `capacity`. O((|pool| + |found|)^2).
void merge_hypotheses(std::vector<Hypothesis>* pool, const std::vector<Hypothesis>& found,
                      int capacity, double separation_m, double separation_rad);

}  // namespace psoloc
