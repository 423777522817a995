#include "core/localize/alm_check.h"

#include <cmath>

namespace psoloc {

AlmCheckResult check_motion(const Pose2& previous, const Pose2& current, const Pose2& odometry,
                            const AlmConfig& config) {
  const Pose2 estimated = Pose2::between(previous, current);
  AlmCheckResult result;
  if (config.check == AlmCheck::kSe2) {
    result.translation_error_m = std::hypot(estimated.x - odometry.x, estimated.y - odometry.y);
    result.rotation_error_rad = std::abs(angle_diff(estimated.theta, odometry.theta));
  } else {
    // Algorithm 4 lines 9-12: differences of displacement lengths and rotation magnitudes.
    result.translation_error_m =
        std::abs(estimated.translation_norm() - odometry.translation_norm());
    result.rotation_error_rad = std::abs(std::abs(estimated.theta) - std::abs(odometry.theta));
  }
  result.passed = result.translation_error_m < config.max_translation_error_m &&
                  result.rotation_error_rad < config.max_rotation_error_rad;
  return result;
}

}  // namespace psoloc

namespace psoloc {

std::optional<PosePair> best_consistent_pair(const std::vector<Hypothesis>& first,
                                             const std::vector<Hypothesis>& second,
                                             const Pose2& odometry, const AlmConfig& config) {
  std::optional<PosePair> best;
  for (const Hypothesis& a : first) {
    for (const Hypothesis& b : second) {
      const PosePair candidate{a, b};
      if (best && candidate.mean_fitness() >= best->mean_fitness()) continue;
      if (check_motion(a.pose, b.pose, odometry, config).passed) best = candidate;
    }
  }
  return best;
}

std::optional<PosePair> PairAcceptance::offer(const std::optional<PosePair>& pair) {
  const double gate = config_.pair_fitness_gate_m;
  if (gate <= 0.0) return pair;  // the paper: consistency alone
  if (pair && pair->mean_fitness() <= gate) return pair;
  if (held_) ++repeats_since_held_;
  if (pair && (!held_ || pair->mean_fitness() < held_->mean_fitness())) held_ = pair;
  if (held_ && repeats_since_held_ >= config_.gate_repeats) return held_;
  return std::nullopt;
}

}  // namespace psoloc
