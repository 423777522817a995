#pragma once

// The ALM integrity check (section 2.3): an estimate is accepted only when its
// motion from the previous estimate agrees with the odometry delta. For Algorithm
// 4 pairs also the choice among several candidate poses per scan and the twin
// gate (AlmConfig::pair_fitness_gate_m) across repeats.

#include <optional>
#include <vector>

#include "core/geometry/pose2.h"
#include "core/localize/hypotheses.h"
#include "core/localize/localizer_config.h"

namespace psoloc {

struct AlmCheckResult {
  bool passed = false;
  double translation_error_m = 0.0;  // delta p
  double rotation_error_rad = 0.0;   // delta omega
};

// `previous` and `current` are map-frame estimates; `odometry` is the measured motion
// from previous to current in the robot frame at `previous`. Both margins must hold.
// kSe2 compares previous^-1 * current with odometry as vectors in the earlier frame;
// kMagnitude is the paper's | |dp_a| - |dp_r| | and | |dw_a| - |dw_r| |.
AlmCheckResult check_motion(const Pose2& previous, const Pose2& current, const Pose2& odometry,
                            const AlmConfig& config);

// One estimate per scan of an Algorithm 4 pair.
struct PosePair {
  Hypothesis first;   // the anchor scan
  Hypothesis second;  // the later scan
  double mean_fitness() const { return 0.5 * (first.fitness + second.fitness); }
};

// The consistent pair (check_motion passes from a to b) with the lowest mean
// fitness over all a in `first`, b in `second`; none when no pair agrees.
// O(|first| * |second|).
std::optional<PosePair> best_consistent_pair(const std::vector<Hypothesis>& first,
                                             const std::vector<Hypothesis>& second,
                                             const Pose2& odometry, const AlmConfig& config);

// Algorithm 4's accept-or-rerun decision across the repeats of one pair. Without
// the twin gate (pair_fitness_gate_m = 0, the paper) any consistent pair is
// accepted at once. With it, a consistent pair above the gate is held, and the
// best held pair is accepted once gate_repeats more repeats found none below it.
class PairAcceptance {
 public:
  explicit PairAcceptance(const AlmConfig& config) : config_(config) {}

  // This repeat's best consistent pair (or none). Returns the pair to accept now.
  std::optional<PosePair> offer(const std::optional<PosePair>& pair);
  // The best consistent pair held so far (accept it when the repeats run out).
  const std::optional<PosePair>& held() const { return held_; }

 private:
  const AlmConfig& config_;
  std::optional<PosePair> held_;
  int repeats_since_held_ = 0;
};

}  // namespace psoloc
