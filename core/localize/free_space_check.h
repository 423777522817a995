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
#include "core/map/map.h"
#include "core/scan/beam_selection.h"

namespace psoloc {

struct FreeSpaceCheck {
  // A ray closer than this to a wall touches it (m). free_space_check_for() derives
  // it from the map; this default is a 5 cm grid's.
  double touch_m = 0.035355339059327376;
  // Only a touch more than this before the beam's end counts (m): the end itself
  // lies on a wall, within the fit a fix allows (GlobalSearchConfig::max_fix_fitness_m).
  double end_margin_m = 0.15;
};

// The check for `map` under the distance structure `distance`. touch_m is how
// near a ray that crosses a wall is sure to pass a point the distance measures to:
// a grid's occupied cell is a wall point at its centre, which a crossing ray passes
// within half a cell diagonal of (a 5 cm grid: 3.5 cm; a 10 cm grid passes rays
// through a diagonal wall 5 cm from either cell); a distance field looks up its
// nodes (half a node diagonal), equidistant wall points are half their spacing
// apart. The coarsest of the map's and the distance structure's applies. Exact
// segments measure the wall itself; the field resolution then stands in for the
// ray's step (sphere tracing needs touch_m > 0).
FreeSpaceCheck free_space_check_for(const Map& map, const DistanceConfig& distance);

// Whether `beam` (robot frame) crosses a wall under `pose`: its ray touches one
// more than end_margin_m before its end.
bool crosses_wall(const BeamRay& beam, const Pose2& pose, const NearestWallDistance& distance,
                  const FreeSpaceCheck& check);

// Share in [0, 1] of `beams` (robot frame) that cross a wall under `pose`; 0 with
// no beams.
double through_wall_share(const std::vector<BeamRay>& beams, const Pose2& pose,
                          const NearestWallDistance& distance, const FreeSpaceCheck& check);

// How far `beam`'s end (robot frame) lies beyond the first wall its ray crosses
// under `pose` (m), measured along the ray; 0 when it crosses none, or when it
// ends still nearing the wall it touches (a grazing beam ending on its wall). For
// a beam known to have gone at least that far (a free ray, beam_selection.h) this
// is how far the map at `pose` contradicts it. Walks the distance structure in
// steps of touch_m past the first touch, O(depth / touch_m) lookups.
double depth_behind_wall(const BeamRay& beam, const Pose2& pose,
                         const NearestWallDistance& distance, const FreeSpaceCheck& check);

}  // namespace psoloc
