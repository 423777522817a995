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
// Positive when the place explains the scan better than the reference.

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
// evidence_floor_m.
double scan_evidence(const GlobalSearchConfig& config, double fitness_m,
                     std::span<const float> residuals, double reference_fitness_m,
                     std::span<const float> reference_residuals,
                     std::span<const float> ranges = {});

// Whether a scan can tell the two places apart point by point: at least two of
// its points (one point fits anything) with residuals more than evidence_floor_m
// apart, the points scan_evidence() weighs as a wall. Without residuals (lengths
// differ, empty) nothing is known against it: true.
bool tells_apart(const GlobalSearchConfig& config, std::span<const float> residuals,
                 std::span<const float> reference_residuals);

}  // namespace psoloc
