#pragma once

// The judge must be right too. A reference pose that its own scan contradicts
// would call a correct estimate wrong: GMapping's reference lags the scans in fast
// turns by 10-20 deg on mit-csail (the scan fits at 4-7 cm when turned by that, at
// 15-19 cm as given), and an odometry blend between reference scans can slip. So
// each reference pose is checked against its scan with the localizer's fitness
// (Eq. 3, the default configuration's beams and truncation) on the map built from
// the corrected log: turned about its own position by any angle beyond the judge's
// rotation tolerance (up to kHeadingSweepTolerances tolerances, in
// kHeadingSweepStepRad steps), does the scan fit better than at the reference? Then
// a pose the judge would call wrong explains the scan better than the judge's
// truth, and the scan is not judged. The check reads the reference and the data
// only, never an estimate, so it cannot favour the localizer under test.

#include <vector>

#include "core/common/result.h"
#include "core/geometry/pose2.h"
#include "core/io/carmen_log.h"
#include "core/map/occupancy_grid.h"

namespace psoloc {

inline constexpr double kHeadingSweepTolerances = 3.0;
inline constexpr double kHeadingSweepStepRad = 0.008726646259971648;  // 0.5 deg

struct ReferenceFit {
  std::vector<double> fit_m;  // per scan: the fit at its reference pose; +inf: too few points
  // Per scan: the scan fits better turned beyond the tolerance than at the reference.
  std::vector<bool> contradicted;
};

// `reference` has one pose per scan of `log`; rotation_tolerance_rad is the judge's.
// Fails when the sizes differ or the map cannot be prepared.
Result<ReferenceFit> check_reference_fit(const OccupancyGrid& map, const CarmenLog& log,
                                         const std::vector<Pose2>& reference,
                                         double rotation_tolerance_rad);

}  // namespace psoloc
