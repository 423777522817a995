#pragma once

// The evidence one scan gives a place against a reference place, in nats
// (multi-hypothesis ALM's residual model: GlobalSearchConfig, "Evidence"; the
// bookkeeping: hypothesis_set.h).
//  - fit_evidence(): the whole scan, from the two mean truncated residuals:
//    n * ln((f_ref + floor) / (f + floor)), n = evidence_beams, the handful of
//    independent residuals a scan is worth.
//  - scan_evidence(): the same, plus what the points that tell the two places
//    apart say as one wall. Both places score the same measured points, and where
//    both put a point within evidence_floor_m of the same residual it says nothing
//    about which is right. The telling points (at least two: one point fits
//    anything) are worth at least one independent residual, where the whole-scan
//    statistic gives them only their share of the scan's n (n * telling / points):
//    the difference is added, as the median of their log residual ratios, each
//    point's residuals floored at its own noise scale (the residuals' line in range,
//    ResidualScale). Without it a small feature was diluted by every point both
//    places explain alike: the door corridor's chamfered end, two of sixty beams,
//    gave its half-turn twin about 0.2 nats a scan, whose lead the forgetting held
//    near 20 times that (4.6 nats, below the dominance margin). Range noise where
//    both places have walls scatters both ways and its median is small; at a fixed
//    floor a few far points 2 and 15 cm from the two places' walls were worth 1.3
//    nats, and a warehouse's half-turn twin led by such points and was fixed 9 m
//    off. When the telling points are the scan's share of one residual or more
//    (places that differ broadly, as a building's look-alikes do), it is
//    fit_evidence() exactly.
//  - The points include the scan's free rays (select_free_rays(),
//    beam_selection.h: beams that saw no wall within their usable range), each
//    one's residual how far the place's wall on it lies short of its end
//    (depth_behind_wall(), free_space_check.h). Judged by its returns alone, a
//    range-limited scan loses exactly the readings that would speak against a
//    place with a wall in front of the truth's: in the warehouse above the
//    truth's far corner was 9.9 m off, its +-5 % readings beyond the laser's 10 m
//    came back as nothing and the short ones remained, and those the twin's dock
//    (0.4 m in front of its wall) fitted better: 5.8 nats for the twin.
// Positive when the place explains the scan better than the reference.

#include <limits>
#include <span>

#include "core/localize/global_config.h"

namespace psoloc {

double fit_evidence(const GlobalSearchConfig& config, double fitness_m, double reference_fitness_m);

// `residuals` and `reference_residuals`: each scan point's truncated distance at
// the two places (ScanFitness::residuals), same points, same order: every beam of
// the scan, not the subsample the fits were made on (a feature narrower than its
// beam step would be invisible). Without them (lengths differ, empty) it is
// fit_evidence(). `ranges`: each point's distance from the robot, for its noise
// scale; without them (lengths differ, empty) every point's floor is
// evidence_floor_m. The first `wall_points` are readings' ends, whose residuals
// show the sensor's noise; the rest are free rays (select_free_rays(),
// beam_selection.h: no wall within the usable range), each residual how far the
// place's wall on it lies short of its end (depth_behind_wall(),
// free_space_check.h). They tell places apart as the points do and are weighed at
// the noise scale of their range, which their residuals (0 wherever the map
// agrees) would understate.
double scan_evidence(const GlobalSearchConfig& config, double fitness_m,
                     std::span<const float> residuals, double reference_fitness_m,
                     std::span<const float> reference_residuals, std::span<const float> ranges = {},
                     size_t wall_points = std::numeric_limits<size_t>::max());

// Whether a scan can tell the two places apart point by point: at least two of
// its points (one point fits anything) with residuals more than evidence_floor_m
// apart, the points scan_evidence() weighs as a wall. Without residuals (lengths
// differ, empty) nothing is known against it: true.
bool tells_apart(const GlobalSearchConfig& config, std::span<const float> residuals,
                 std::span<const float> reference_residuals);

}  // namespace psoloc
