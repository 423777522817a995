#include "core/localize/local_refinement.h"

namespace psoloc {

Hypothesis refine_pose(const ScanFitness& fitness, const Hypothesis& start,
                       const RefinementConfig& config, int64_t* evaluations,
                       const MotionPrior* prior) {
  Hypothesis best = start;
  double step_m = config.initial_step_m;
  double step_rad = config.initial_step_rad;
  for (int iteration = 0; iteration < config.iterations; ++iteration) {
    bool improved = false;
    const Pose2 moves[6] = {{step_m, 0, 0},  {-step_m, 0, 0},  {0, step_m, 0},
                            {0, -step_m, 0}, {0, 0, step_rad}, {0, 0, -step_rad}};
    for (const Pose2& move : moves) {
      const Pose2 candidate(best.pose.x + move.x, best.pose.y + move.y,
                            normalize_angle(best.pose.theta + move.theta));
      const double f =
          fitness.evaluate(candidate) + (prior != nullptr ? prior->penalty(candidate) : 0.0);
      ++*evaluations;
      if (f < best.fitness) {
        best = {candidate, f};
        improved = true;
      }
    }
    if (!improved) {
      step_m *= 0.5;
      step_rad *= 0.5;
    }
  }
  return best;
}

}  // namespace psoloc
