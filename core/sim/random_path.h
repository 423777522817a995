#pragma once

// Random paths through a world: the bench must drive paths nobody drew, because
// rules found on one hand-drawn path per world need not hold on another. A random
// path is drawn like the hand paths: a start uniformly in the free space, then
// straight legs joined by turns on the spot (a waypoint where only the heading
// changes, then a straight drive), each leg keeping the world's clearance.
//
// The world's twins are spelled for its hand path's start. For a random start
// they may not apply; first_unique_step() then rules a non-applying twin out at
// once (its image leaves the free space or sees something else), so on a random
// path the coverage after the first unique observation is an upper estimate
// (a twin that does apply there is not listed), while wrong verified poses are
// judged against the truth and stay exact.

#include <cstdint>
#include <vector>

#include "core/common/result.h"
#include "core/geometry/pose2.h"
#include "core/sim/world.h"

namespace psoloc {

struct RandomPathOptions {
  // Total length of the legs, m; 0 = the length of the world's hand path, so a
  // random run has about as many scans as the hand-path run it stands beside.
  double length_m = 0.0;
  double min_leg_m = 0.5;  // shortest straight leg, m (the last may end the path short of it)
  double max_leg_m = 6.0;  // longest straight leg, m (the hand paths' legs are 1-6 m)
  // Least distance of every point of the path from every wall, m; validate()'s.
  double min_clearance_m = kMinClearanceM;
};

// Fails, naming the field, on a non-finite or negative length_m, min_leg_m <= 0,
// max_leg_m < min_leg_m or min_clearance_m <= 0; fails, naming the world, when no
// start or no first leg keeps the clearance.
Status validate(const RandomPathOptions& options);

// The waypoints of the random path of `seed` through `world` (same seed, same
// path): the start, then per leg a turn on the spot to the leg's heading and the
// leg's end. The first leg starts in the start's heading. Every leg keeps
// min_clearance_m from every wall, so it crosses none.
Result<std::vector<Pose2>> random_waypoints(const World& world, uint64_t seed,
                                            const RandomPathOptions& options = {});

// `world` with its waypoints replaced by the random path of `seed` (the same map
// and twins); checked with validate(world, options.min_clearance_m).
Result<World> with_random_path(const World& world, uint64_t seed,
                               const RandomPathOptions& options = {});

// The length of the world's hand path, m: the sum of its straight moves.
double path_length_m(const std::vector<Pose2>& waypoints);

}  // namespace psoloc
