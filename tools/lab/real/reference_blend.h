#pragma once

// The reference pose of every scan of a log when only some scans have a ground-
// truth pose (the GMapping reference covers ~1 scan per metre or 0.5 rad).
//
// A scan i between referenced scans j0 < i < j1 gets the raw odometry
// extrapolated forward from j0 and backward from j1, blended by the odometry
// motion done since j0 (travel + kMetresPerRadian per radian turned). The two
// extrapolations' disagreement, the spread, bounds how far the odometry can be
// trusted there: on aces it slips by 5-7 deg within one 30 deg turn on the spot,
// where a one-sided extrapolation misjudged correct poses by 10 deg. Scans before
// the first or after the last referenced scan have one extrapolation and an
// infinite spread; referenced scans have their own pose and spread 0.

#include <optional>
#include <vector>

#include "core/common/result.h"
#include "core/geometry/pose2.h"

namespace psoloc {

struct BlendedReference {
  std::vector<Pose2> pose;         // one per scan
  std::vector<double> spread_m;    // |forward - backward| translation
  std::vector<double> spread_rad;  // |forward - backward| heading
};

inline constexpr double kMetresPerRadian = 0.5;

// `direct[i]`: scan i's ground-truth pose, if it has one; `odometry[i]`: its raw
// odometry pose. Fails when the sizes differ or no scan has a pose.
Result<BlendedReference> blend_reference(const std::vector<std::optional<Pose2>>& direct,
                                         const std::vector<Pose2>& odometry);

}  // namespace psoloc
