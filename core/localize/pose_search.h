#pragma once

// PoseSearch: one optimizer run over (x, y, theta) for one scan, seeded in free
// space, returning its distinct minima (optionally refined). ALM decides whether to
// accept one of them or to disperse the swarm and call this again.

#include <cstdint>
#include <optional>
#include <vector>

#include "core/fitness/fitness.h"
#include "core/localize/hypotheses.h"
#include "core/localize/localizer_config.h"
#include "core/localize/motion_prior.h"
#include "core/map/search_space.h"
#include "core/optimize/optimizer.h"

namespace psoloc {

// Restricts a search to a box around a prediction (tracking on large maps).
struct SearchWindow {
  Pose2 center;
  double half_width_m = 0.0;
  double half_width_rad = 0.0;
};

struct PoseSearchResult {
  std::vector<Hypothesis> hypotheses;  // best first; never empty
  OptimizationResult run;
  int64_t evaluations = 0;  // optimizer + refinement
};

class PoseSearch {
 public:
  // All references must outlive this object.
  PoseSearch(const Optimizer& optimizer, const SearchSpace& space, const LocalizerConfig& config);

  // With a prior, the optimizer and the refinement minimize Eq. (3) + prior->penalty
  // (tracking), and the hypotheses' fitness is that sum.
  PoseSearchResult search(const ScanFitness& fitness, const std::optional<SearchWindow>& window,
                          uint64_t seed, const MotionPrior* prior = nullptr) const;

 private:
  const Optimizer& optimizer_;
  const SearchSpace& space_;
  const LocalizerConfig& config_;
};

}  // namespace psoloc
