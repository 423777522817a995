#pragma once

// Wall-map extraction from scans with known poses, the paper's section 2.4 map
// pipeline: accumulate the scan points in the map frame, extract lines by seeded
// sequential RANSAC, merge collinear segments, and intersect neighbouring segments
// into corners. Closed chains of corners become polygons; the rest free segments.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/common/result.h"
#include "core/map/segment.h"
#include "core/map/wall_map.h"
#include "core/mapping/occupancy_mapping.h"

namespace psoloc {

struct LineExtractionConfig {
  double voxel_m = 0.02;               // points are thinned to one per voxel first
  double inlier_distance_m = 0.04;     // RANSAC: a point this close to a line supports it
  int ransac_iterations = 300;         // hypotheses per extracted line
  int min_inliers = 15;                // stop when the best line has fewer supporting points
  double max_gap_m = 0.25;             // split a line's inliers at gaps wider than this
  double min_segment_length_m = 0.15;  // shorter pieces are dropped as clutter
  int max_lines = 500;                 // hard stop
  double merge_angle_rad = 0.08;       // collinear merge: direction difference, ~4.6 deg
  double merge_distance_m = 0.05;      // collinear merge: offset between the lines
  double corner_distance_m = 0.3;      // an end joins a corner at most this far from it
  double corner_min_angle_rad = 0.35;  // only segments at least ~20 deg apart make corners
  uint64_t seed = 1;
};

// Checks ranges; the message names the field ("walls.voxel_m is 0, must be > 0").
Status validate(const LineExtractionConfig& config);

// The usable returns of every scan (no-returns dropped) in the map frame.
std::vector<Eigen::Vector2d> accumulate_scan_points(const std::vector<PosedScan>& scans);

// One per voxel (the first point that falls in it), so dense areas do not dominate.
std::vector<Eigen::Vector2d> voxel_downsample(const std::vector<Eigen::Vector2d>& points,
                                              double voxel_m);

// Sequential RANSAC with a total-least-squares refit of each line's inliers.
// Deterministic for a given config.seed. O(lines * iterations * points).
std::vector<Segment> extract_segments(const std::vector<Eigen::Vector2d>& points,
                                      const LineExtractionConfig& config);

// Merges segments that lie on the same line and overlap or nearly touch.
std::vector<Segment> merge_collinear_segments(std::vector<Segment> segments,
                                              const LineExtractionConfig& config);

// Snaps neighbouring segment ends to the intersection of their lines and chains
// the segments: closed chains become polygons, everything else free segments.
WallMap build_wall_map(const std::vector<Segment>& segments, const LineExtractionConfig& config);

// The whole pipeline. Fails on a bad config or when no wall is found.
Result<WallMap> extract_wall_map(const std::vector<PosedScan>& scans,
                                 const LineExtractionConfig& config);

}  // namespace psoloc
