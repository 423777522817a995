#pragma once

// WallMapFitness: does a wall map built from a log explain that log's own scans?
// `map build --walls` runs it after building and refuses an unfit map. At the known
// (corrected) poses, every beam endpoint should lie on a wall and every pose in the
// free space; the occupancy grid built from the same scans is the yardstick.
//
// Tolerance, from the data and not tuned to a building: sigma is the robust spread
// (1.4826 x median absolute residual) of the endpoints about the walls they support
// (those within 3 sigma, iterated to a fixed point from the RANSAC inlier band), i.e.
// range noise plus the corrected poses' noise as the localizer sees them. An endpoint is explained
// within tolerance = max(3 sigma, voxel) of a wall (the walls are fit to voxel-thinned points, so
// they cannot be placed finer than a voxel), and by the grid within tolerance + half a cell of an
// occupied cell's centre (the grid's quantization).
//
// Verdict, with no number to tune: a scan is explained by a map when more than half
// of its endpoints are (the breakdown point of a robust fit: a minority of clutter
// cannot move the pose the majority pins). The wall map is fit when (a) it explains
// every scan the grid explains (a scan it does not is a place where the robot sees
// walls that the map lacks: the localizer has only odometry there), (b) it tells a
// right pose from a wrong one at least as well as the grid: the ratio of the share
// explained at the true poses to the share explained at poses that would count as
// wrong (0.5 m or 10 deg off) is at least the grid's (a map of many short segments
// explains clutter anywhere, so the localizer drifts on it undetected), and (c) every
// pose that lies in the grid's free space also lies in the wall map's (a robot
// outside the search space can never be found). The endpoint shares are reported
// for information; on Intel a map that leaves 7 % of the endpoints unexplained
// (grid: 3 %) still localizes at 3.1 cm (docs/results/walls/).

#include <cstddef>
#include <string>
#include <vector>

#include "core/map/occupancy_grid.h"
#include "core/map/wall_map.h"
#include "core/mapping/line_extraction.h"
#include "core/mapping/occupancy_mapping.h"

namespace psoloc {

struct WallMapFitness {
  size_t endpoints = 0;         // beam endpoints checked (returns only)
  double noise_m = 0.0;         // sigma, see above
  double tolerance_m = 0.0;     // max(3 sigma, voxel)
  double wall_explained = 0.0;  // share of endpoints within tolerance of a wall
  double grid_explained = 0.0;  // share within tolerance + half a cell of an occupied cell
  size_t scans = 0;             // scans with at least one return
  size_t wall_pinned = 0;       // scans of which the walls explain more than half the endpoints
  size_t grid_pinned = 0;       // the same for the grid
  size_t lost_scans = 0;        // explained by the grid, not by the walls
  size_t first_lost_scan = 0;   // index (in `scans`) of the first lost scan
  size_t longest_lost_run = 0;  // most consecutive lost scans
  // Chance explanations: the share of endpoints explained at poses that would count
  // as wrong (0.5 m along +-x and +-y of the robot, +-10 deg), over a sample of scans.
  // A map of many short segments explains the scans wherever the robot is: then the
  // localizer cannot tell the right pose from a wrong one.
  double wall_chance = 0.0;
  double grid_chance = 0.0;
  size_t poses = 0;                // scan poses in the grid's free space
  size_t poses_in_free_space = 0;  // of those, inside the wall map's search space
  bool fit = false;
  std::string reason;  // why it is unfit (empty when fit)
};

// `map` and `grid` built from `scans` (their poses taken as true); `lines` is the
// extraction's configuration (its inlier band and voxel size). O(endpoints * log walls).
WallMapFitness measure_wall_map_fitness(const WallMap& map, const OccupancyGrid& grid,
                                        const std::vector<PosedScan>& scans,
                                        const LineExtractionConfig& lines);

// One line with the numbers and the verdict, e.g. "fit for localization: 91.2 % of
// 163 402 endpoints within 4.1 cm of a wall (grid: 97.0 %), ...".
std::string describe(const WallMapFitness& fitness);

}  // namespace psoloc
