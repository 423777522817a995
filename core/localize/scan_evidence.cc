#include "core/localize/scan_evidence.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/localize/pose_covariance.h"

namespace psoloc {
namespace {

// Fewer points than this do not make a group worth a whole residual: one point
// fits anything (pose_covariance.h: a direction fewer than two points see is
// unseen).
constexpr size_t kMinTellingPoints = 2;

// The median (the mean of the middle two of an even count: antisymmetric, as the
// evidence must be). Reorders `values`; not empty.
double median_of(std::vector<double>& values) {
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  if (values.size() % 2 == 1) return *middle;
  return 0.5 * (*middle + *std::max_element(values.begin(), middle));
}

// The points whose residuals at the two places differ by more than the floor.
std::vector<size_t> telling_points(const GlobalSearchConfig& config,
                                   std::span<const float> residuals,
                                   std::span<const float> reference_residuals) {
  std::vector<size_t> points;
  if (residuals.empty() || reference_residuals.size() != residuals.size()) return points;
  for (size_t i = 0; i < residuals.size(); ++i) {
    if (std::abs(residuals[i] - reference_residuals[i]) > config.evidence_floor_m) {
      points.push_back(i);
    }
  }
  return points;
}

}  // namespace

bool tells_apart(const GlobalSearchConfig& config, std::span<const float> residuals,
                 std::span<const float> reference_residuals) {
  if (residuals.empty() || reference_residuals.size() != residuals.size()) return true;
  return telling_points(config, residuals, reference_residuals).size() >= kMinTellingPoints;
}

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
                     std::span<const float> reference_residuals, std::span<const float> ranges,
                     size_t wall_points) {
  double evidence = fit_evidence(config, fitness_m, reference_fitness_m);
  const size_t n = residuals.size();
  if (n == 0 || reference_residuals.size() != n) return evidence;
  const double floor = config.evidence_floor_m;
  // The points that tell the two places apart.
  const std::vector<size_t> telling = telling_points(config, residuals, reference_residuals);
  // The whole-scan statistic gives the telling points their share of the scan's n
  // residuals; a wall one place sees and the other does not is worth at least one,
  // as much as its median point says. Points that only scatter (range noise where
  // both places have walls) split both ways and their median says little; a
  // dissenting point or two (a noisy beam at the wall's edge) does not silence the
  // wall, as a vote of every point did (door corridor at +-5 %: 3 chamfer points
  // for the truth and 1 for the twin told nothing).
  const double share =
      config.evidence_beams * static_cast<double>(telling.size()) / static_cast<double>(n);
  if (telling.size() < kMinTellingPoints || share >= 1.0) return evidence;
  // Each point's residuals compared at its own noise scale: at 8 m and +-5 % a few
  // centimetres are noise, and a far point 2 cm from one place's wall and 15 cm
  // from the other's was worth 1.3 nats with the floor alone (a warehouse's
  // half-turn twin led the truth by such points and was fixed 9.2 m off on a
  // random path); 0.3 at a 35 cm scale.
  // The scale is the sensor's as the better fit of the two shows it (the same
  // whichever place is the reference), range standing in for depth (no wall
  // normals here; at grazing incidence it overstates the scale). Fitted only here,
  // where it is used: most comparisons have no telling points.
  const bool scaled = ranges.size() == n;
  ResidualScale scale;
  if (scaled) {
    const size_t fitted = std::min(wall_points, n);
    const std::span<const float> better =
        (fitness_m < reference_fitness_m ? residuals : reference_residuals).first(fitted);
    scale = fit_residual_scale(std::vector<double>(ranges.begin(), ranges.begin() + fitted),
                               std::vector<double>(better.begin(), better.end()));
  }
  std::vector<double> log_ratios;
  log_ratios.reserve(telling.size());
  for (const size_t i : telling) {
    const double point_floor = scaled ? std::max(floor, scale.at(ranges[i])) : floor;
    log_ratios.push_back(
        std::log((residuals[i] + point_floor) / (reference_residuals[i] + point_floor)));
  }
  evidence -= (1.0 - share) * median_of(log_ratios);
  return evidence;
}

}  // namespace psoloc
