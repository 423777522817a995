#include "core/localize/scan_evidence.h"

#include <algorithm>
#include <cmath>

namespace psoloc {
namespace {

// Fewer points than this do not make a group worth a whole residual: one point
// fits anything (pose_covariance.h: a direction fewer than two points see is
// unseen).
constexpr size_t kMinTellingPoints = 2;
}  // namespace

double fit_evidence(const GlobalSearchConfig& config, double fitness_m,
                    double reference_fitness_m) {
  // The floor adds to the residual scale instead of clipping it: clipped, every fit
  // below the floor was equal, so with a good sensor (+-1 %: 0.5 cm fits) a feature
  // a few beams see (a chamfered corridor end: +2 cm on one scan) was no evidence at
  // all, while the same feature counted at +-5 % (door corridor: 0 of 254 scans
  // verified at +-1 %, 41 at +-5 %).
  const double floor = config.evidence_floor_m;
  return -config.evidence_beams * std::log((std::max(fitness_m, 0.0) + floor) /
                                           (std::max(reference_fitness_m, 0.0) + floor));
}

double scan_evidence(const GlobalSearchConfig& config, double fitness_m,
                     std::span<const float> residuals, double reference_fitness_m,
                     std::span<const float> reference_residuals) {
  double evidence = fit_evidence(config, fitness_m, reference_fitness_m);
  const size_t n = residuals.size();
  if (n == 0 || reference_residuals.size() != n) return evidence;
  // The points that tell the two places apart: residuals more than the floor apart.
  const double floor = config.evidence_floor_m;
  double telling_sum = 0.0, telling_reference_sum = 0.0;
  size_t telling = 0, for_place = 0;
  for (size_t i = 0; i < n; ++i) {
    if (std::abs(residuals[i] - reference_residuals[i]) > floor) {
      telling_sum += residuals[i];
      telling_reference_sum += reference_residuals[i];
      ++telling;
      if (residuals[i] < reference_residuals[i]) ++for_place;
    }
  }
  // A wall one place sees and the other does not is near every telling point under
  // that place: the points agree on which. Points that disagree are range noise
  // where both places have walls at different distances (far beams at +-5 %).
  const bool one_wall = for_place == 0 || for_place == telling;
  // The whole-scan statistic gives the telling points their share of the scan's n
  // residuals; a wall one place sees and the other does not is worth at least one.
  const double share =
      config.evidence_beams * static_cast<double>(telling) / static_cast<double>(n);
  if (telling >= kMinTellingPoints && share < 1.0 && one_wall) {
    const double m = telling_sum / static_cast<double>(telling);
    const double m_reference = telling_reference_sum / static_cast<double>(telling);
    evidence -= (1.0 - share) * std::log((m + floor) / (m_reference + floor));
  }
  return evidence;
}

}  // namespace psoloc
