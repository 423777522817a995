#pragma once

// OccupancyGrid: a ROS-style occupancy grid (nav_msgs/OccupancyGrid semantics).
// Cell (col, row) with row 0 at the *bottom* (lowest y) of the map; the image
// readers flip map_server's top-row-first images into this order.

#include <cstdint>
#include <utility>
#include <vector>

#include "core/common/result.h"
#include "core/geometry/pose2.h"

namespace psoloc {

struct OccupancyGrid {
  static constexpr int8_t kUnknown = -1;
  static constexpr int8_t kFree = 0;
  static constexpr int8_t kOccupied = 100;

  int width = 0;               // cells
  int height = 0;              // cells
  double resolution_m = 0.05;  // m per cell
  Pose2 origin;                // pose of the lower-left corner of cell (0, 0) in the map frame
  std::vector<int8_t> cells;   // row-major, size width * height; -1 unknown, 0..100 occupancy %

  // Occupancy above this is a wall (percent, 0..100); below free_threshold is free space.
  int occupied_threshold = 65;
  int free_threshold = 20;

  int8_t at(int col, int row) const { return cells[static_cast<size_t>(row) * width + col]; }
  bool is_occupied(int col, int row) const { return at(col, row) >= occupied_threshold; }
  bool is_free(int col, int row) const {
    const int8_t v = at(col, row);
    return v >= 0 && v <= free_threshold;
  }
  // Centre of a cell in the map frame (origin yaw applied).
  Eigen::Vector2d cell_center(int col, int row) const;
  // Cell containing a map-frame point; false when outside the grid.
  bool world_to_cell(const Eigen::Vector2d& p, int* col, int* row) const;
  // Axis-aligned map-frame bounds of the whole grid (all four corners, yaw applied): {min, max}.
  std::pair<Eigen::Vector2d, Eigen::Vector2d> bounds() const;
};

// The centres of the occupied cells: a grid's "walls", in the map frame.
std::vector<Eigen::Vector2d> occupied_cell_centers(const OccupancyGrid& grid);

// Checks dimensions, resolution > 0, finite origin, cells.size() == width * height,
// cell values in {-1} U [0, 100], and 0 <= free_threshold < occupied_threshold <= 100.
Status validate(const OccupancyGrid& grid);

}  // namespace psoloc
