#pragma once

// Occupancy grid mapping with known poses (Thrun, Burgard, Fox, "Probabilistic
// Robotics", Table 9.1): every beam is ray-cast through the grid (Bresenham);
// the cells it crosses get a miss log-odds increment, the endpoint cell a hit
// increment, and each cell's log-odds is clamped so a later change of the world can
// still flip it. A no-return reading (at or beyond range_max) clears free space
// only up to a cap and marks nothing occupied. Used by `psoloc map build` on
// SLAM-corrected logs, whose poses are taken as known.

#include <Eigen/Core>
#include <vector>

#include "core/common/result.h"
#include "core/geometry/pose2.h"
#include "core/map/occupancy_grid.h"
#include "core/scan/scan.h"

namespace psoloc {

struct OccupancyMappingConfig {
  double resolution_m = 0.05;     // m per cell
  double log_odds_hit = 0.85;     // added at a beam's endpoint, ln(0.7 / 0.3)
  double log_odds_miss = -0.4;    // added along a beam, ln(0.4 / 0.6)
  double log_odds_min = -2.0;     // clamp, about p = 0.12
  double log_odds_max = 3.5;      // clamp, about p = 0.97
  double max_range_m = 0.0;       // returns beyond this are no-returns (0 = the laser's range_max)
  double no_return_free_m = 5.0;  // a no-return clears free space this far (0 = not at all)
  double margin_m = 1.0;          // border added around the observed area
  double occupied_probability = 0.65;  // p above this -> occupied in the output grid
  double free_probability = 0.196;     // p below this -> free (map_server's defaults)
  int max_cells = 100'000'000;         // refuse larger grids (memory guard)
};

// One scan with its known robot pose in the map frame.
struct PosedScan {
  Pose2 pose;
  Scan scan;
};

// Checks every field (resolution > 0, hit > 0 > miss, min < 0 < max, ...); the
// message names the field, e.g. "mapping.resolution_m is 0, must be > 0".
Status validate(const OccupancyMappingConfig& config);

// Log-odds accumulator over a fixed axis-aligned area.
class OccupancyMapper {
 public:
  // The grid covers [min, max] (map frame, m). Fails on a bad config or an area
  // that needs more than config.max_cells cells.
  static Result<OccupancyMapper> create(const OccupancyMappingConfig& config,
                                        const Eigen::Vector2d& min, const Eigen::Vector2d& max);

  // Ray-casts every beam of every laser from robot_pose. O(total beam length / resolution).
  void insert(const Scan& scan, const Pose2& robot_pose);

  // The trinary grid: observed cells by threshold, never-touched cells unknown.
  OccupancyGrid grid() const;
  double log_odds(int col, int row) const { return log_odds_[index(col, row)]; }
  bool observed(int col, int row) const { return observed_[index(col, row)] != 0; }
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  OccupancyMapper(const OccupancyMappingConfig& config, const Eigen::Vector2d& origin, int width,
                  int height);
  size_t index(int col, int row) const { return static_cast<size_t>(row) * width_ + col; }
  bool cell_of(const Eigen::Vector2d& p, int* col, int* row) const;
  void update(int col, int row, double delta);
  // Misses on the cells from (c0, r0) up to, not including, (c1, r1); a hit at
  // (c1, r1) when hit is set. Cells outside the grid are skipped.
  void trace(int c0, int r0, int c1, int r1, bool hit);

  OccupancyMappingConfig config_;
  Eigen::Vector2d origin_;  // lower-left corner of cell (0, 0)
  int width_ = 0;
  int height_ = 0;
  std::vector<float> log_odds_;
  std::vector<uint8_t> observed_;
};

// The endpoints of a scan's returns (and of no-returns cut at the free cap) in the
// map frame, for sizing a map before building it.
std::vector<Eigen::Vector2d> beam_endpoints(const Scan& scan, const Pose2& robot_pose,
                                            const OccupancyMappingConfig& config);

// Two passes: bounds from all beam endpoints and poses, then the log-odds update.
Result<OccupancyGrid> build_occupancy_grid(const std::vector<PosedScan>& scans,
                                           const OccupancyMappingConfig& config);

}  // namespace psoloc
