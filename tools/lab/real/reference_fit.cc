#include "tools/lab/real/reference_fit.h"

#include <cmath>
#include <limits>
#include <string>

#include "core/fitness/fitness.h"
#include "core/localize/localizer_config.h"
#include "core/localize/prepared_map.h"
#include "core/scan/beam_selection.h"

namespace psoloc {

Result<ReferenceFit> check_reference_fit(const OccupancyGrid& map, const CarmenLog& log,
                                         const std::vector<Pose2>& reference,
                                         double rotation_tolerance_rad) {
  const size_t n = log.scans.size();
  if (reference.size() != n) {
    return make_error("reference check: " + std::to_string(reference.size()) + " poses for " +
                      std::to_string(n) + " scans");
  }
  const LocalizerConfig config = default_preset();
  Result<std::shared_ptr<const PreparedMap>> prepared = prepare_map(Map(map), config.distance);
  if (!prepared.ok()) return make_error("reference check: " + prepared.error());
  ScanFitness fitness(*(*prepared)->distance, nullptr, config.fitness);

  const auto steps = static_cast<int>(
      std::floor(kHeadingSweepTolerances * rotation_tolerance_rad / kHeadingSweepStepRad));
  ReferenceFit out;
  out.fit_m.assign(n, std::numeric_limits<double>::infinity());
  out.contradicted.assign(n, false);
  for (size_t i = 0; i < n; ++i) {
    fitness.set_points(select_wall_points(log.scans[i].scan, config.beams));
    if (fitness.point_count() < kMinWallPoints) continue;
    const Pose2& r = reference[i];
    out.fit_m[i] = fitness.evaluate(r);
    for (int k = -steps; k <= steps && !out.contradicted[i]; ++k) {
      const double turn = k * kHeadingSweepStepRad;
      if (std::fabs(turn) <= rotation_tolerance_rad) continue;
      out.contradicted[i] = fitness.evaluate(Pose2(r.x, r.y, r.theta + turn)) < out.fit_m[i];
    }
  }
  return out;
}

}  // namespace psoloc
