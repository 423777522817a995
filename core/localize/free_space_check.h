#pragma once

// Free-space consistency of a pose: the share of a scan's beams whose ray, from
// its laser to its end, touches a mapped wall well before its end. The fitness
// (Eq. 3, a likelihood field) scores only where each beam ends, so a beam that
// ends short of a wall (a person, furniture the map does not hold) costs the right
// pose as much as one that passes through a wall costs a wrong one. Only the
// second is impossible under the map (the beam model's "short" reading is not):
// fr079, among unmapped clutter, places 20-32 m away fitted the scans better than
// the right pose (0.08 against 0.25 m) while 35-69 % of their beams crossed walls,
// against 0-14 % at the right pose (docs/results/integrity/before_after.md).
// Cost: sphere tracing on the distance field, O(range / step) lookups per beam.

#include <vector>

#include "core/distance/nearest_wall_distance.h"
#include "core/geometry/pose2.h"
#include "core/scan/beam_selection.h"

namespace psoloc {

struct FreeSpaceCheck {
  // A ray closer than this to a wall touches it (m): a 5 cm grid's occupied cell
  // is a wall point at its centre, which a crossing ray passes within half a
  // diagonal (3.5 cm) of.
  double touch_m = 0.035;
  // Only a touch more than this before the beam's end counts (m): the end itself
  // lies on a wall, within the fit a fix allows (GlobalSearchConfig::max_fix_fitness_m).
  double end_margin_m = 0.15;
};

// Share in [0, 1] of `beams` (robot frame) that cross a wall under `pose`; 0 with
// no beams.
double through_wall_share(const std::vector<BeamRay>& beams, const Pose2& pose,
                          const NearestWallDistance& distance, const FreeSpaceCheck& check);

}  // namespace psoloc
