#pragma once

// Is a reference pose fit to judge an estimate by? A reference that its own scan
// contradicts would call a correct estimate wrong: GMapping's reference lags the
// scans in fast turns by 10-20 deg on mit-csail (the scan fits at 4-7 cm turned by
// that, at 15-19 cm as given). The check turns the scan about the reference
// position by every angle beyond the judge's rotation tolerance, up to
// kHeadingSweepTolerances tolerances in kHeadingSweepStepRad steps: if it fits the
// map better anywhere there, a pose the judge would call wrong explains the scan
// better than the judge's truth. It reads the reference and the data only, never an
// estimate, so it cannot favour the localizer under test. One rule for every judge
// (the lab benches and the real-log tests).

#include "core/fitness/fitness.h"
#include "core/geometry/pose2.h"

namespace psoloc {

inline constexpr double kHeadingSweepTolerances = 3.0;
inline constexpr double kHeadingSweepStepRad = 0.008726646259971648;  // 0.5 deg

// `fitness` holds the scan's wall points (at least kMinWallPoints of them).
bool reference_contradicted(const ScanFitness& fitness, const Pose2& reference,
                            double rotation_tolerance_rad);

}  // namespace psoloc
