#pragma once

// RegionMask: a coarse raster that answers most point-in-region queries of a
// polygonal region with one byte load. A cell that no boundary edge comes near
// lies wholly inside or wholly outside; only cells an edge touches (and points
// off the raster) are kUnknown and need the exact test. So a caller that falls
// back to the exact test on kUnknown gets exactly the exact test's answers.
// The free-space test per fitness evaluation was ~10 % of a PSO run as an exact
// crossing-number test (callgrind, docs/results/microbench.md).

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "core/map/wall_map.h"

namespace psoloc {

class RegionMask {
 public:
  enum class State : uint8_t { kOutside = 0, kInside = 1, kUnknown = 2 };
  static constexpr int kDefaultCellsPerSide = 256;  // 64 KB at most

  // An empty mask: every point is kUnknown.
  RegionMask() = default;
  // Covers the box lo..hi plus one cell on each side, with at most
  // max_cells_per_side cells along the longer side. `boundary` holds every polygon
  // whose edges bound the region; `exact` is the region's exact test, called once
  // per run of edge-free cells along a row. O(cells + edge length in cells +
  // runs * cost of exact). A degenerate or non-finite box gives an empty mask.
  RegionMask(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi,
             std::span<const Polygon> boundary,
             const std::function<bool(const Eigen::Vector2d&)>& exact,
             int max_cells_per_side = kDefaultCellsPerSide);

  State state(const Eigen::Vector2d& p) const {
    const double fx = (p.x() - origin_x_) * inv_cell_;
    const double fy = (p.y() - origin_y_) * inv_cell_;
    // Also false for NaN.
    if (!(fx >= 0.0 && fy >= 0.0 && fx < width_ && fy < height_)) return State::kUnknown;
    const size_t col = static_cast<size_t>(fx);
    const size_t row = static_cast<size_t>(fy);
    return static_cast<State>(cells_[row * static_cast<size_t>(width_) + col]);
  }

  int width() const { return width_; }    // cells along x
  int height() const { return height_; }  // cells along y
  double cell_size_m() const { return cell_; }

 private:
  void mark_edge(const Eigen::Vector2d& a, const Eigen::Vector2d& b);

  std::vector<uint8_t> cells_;  // State per cell, row-major
  int width_ = 0;
  int height_ = 0;
  double origin_x_ = 0.0, origin_y_ = 0.0;  // corner of cell (0, 0), m
  double cell_ = 0.0;                       // cell side, m
  double inv_cell_ = 0.0;
};

}  // namespace psoloc
