#include "tools/lab/real/reference_fit.h"

#include <string>

#include "core/eval/reference_check.h"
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

  ReferenceFit out;
  out.contradicted.assign(n, false);
  for (size_t i = 0; i < n; ++i) {
    fitness.set_points(select_wall_points(log.scans[i].scan, config.beams));
    if (fitness.point_count() < kMinWallPoints) continue;
    out.contradicted[i] = reference_contradicted(fitness, reference[i], rotation_tolerance_rad);
  }
  return out;
}

}  // namespace psoloc
