#include "core/eval/reference_check.h"

#include <cmath>

namespace psoloc {

bool reference_contradicted(const ScanFitness& fitness, const Pose2& reference,
                            double rotation_tolerance_rad) {
  const double at_reference = fitness.evaluate(reference);
  const auto steps = static_cast<int>(
      std::floor(kHeadingSweepTolerances * rotation_tolerance_rad / kHeadingSweepStepRad));
  for (int k = -steps; k <= steps; ++k) {
    const double turn = k * kHeadingSweepStepRad;
    if (std::fabs(turn) <= rotation_tolerance_rad) continue;
    if (fitness.evaluate(Pose2(reference.x, reference.y, reference.theta + turn)) < at_reference) {
      return true;
    }
  }
  return false;
}

}  // namespace psoloc
