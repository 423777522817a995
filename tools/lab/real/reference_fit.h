#pragma once

// Every reference pose of a log checked against its own scan on the log's map, with
// the localizer's fitness (Eq. 3, the default configuration's beams and truncation)
// and core/eval/reference_check.h's rule.

#include <vector>

#include "core/common/result.h"
#include "core/geometry/pose2.h"
#include "core/io/carmen_log.h"
#include "core/map/occupancy_grid.h"

namespace psoloc {

struct ReferenceFit {
  // Per scan: reference_contradicted() (core/eval/reference_check.h).
  std::vector<bool> contradicted;
};

// `reference` has one pose per scan of `log`; rotation_tolerance_rad is the judge's.
// Fails when the sizes differ or the map cannot be prepared.
Result<ReferenceFit> check_reference_fit(const OccupancyGrid& map, const CarmenLog& log,
                                         const std::vector<Pose2>& reference,
                                         double rotation_tolerance_rad);

}  // namespace psoloc
