#include "core/map/region_mask.h"

#include <algorithm>
#include <cmath>

namespace psoloc {

RegionMask::RegionMask(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi,
                       std::span<const Polygon> boundary,
                       const std::function<bool(const Eigen::Vector2d&)>& exact,
                       int max_cells_per_side) {
  const Eigen::Vector2d extent = hi - lo;
  const double longer = std::max(extent.x(), extent.y());
  if (!lo.allFinite() || !hi.allFinite() || !(longer > 0.0) || extent.minCoeff() < 0.0) return;
  // One spare cell on each side, so points on the box's edges fall inside the raster.
  const int inner = std::max(max_cells_per_side, 3) - 2;
  cell_ = longer / inner;
  inv_cell_ = 1.0 / cell_;
  width_ = std::min(static_cast<int>(std::ceil(extent.x() * inv_cell_)), inner) + 2;
  height_ = std::min(static_cast<int>(std::ceil(extent.y() * inv_cell_)), inner) + 2;
  origin_x_ = lo.x() - cell_;
  origin_y_ = lo.y() - cell_;
  cells_.assign(static_cast<size_t>(width_) * static_cast<size_t>(height_),
                static_cast<uint8_t>(State::kOutside));

  for (const Polygon& polygon : boundary) {
    for (size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
      mark_edge(polygon[j], polygon[i]);
    }
  }
  // Two neighbouring edge-free cells share their state (no edge separates their
  // centres), so one exact test per run of them along a row.
  for (int row = 0; row < height_; ++row) {
    uint8_t* line = &cells_[static_cast<size_t>(row) * static_cast<size_t>(width_)];
    int col = 0;
    while (col < width_) {
      if (line[col] == static_cast<uint8_t>(State::kUnknown)) {
        ++col;
        continue;
      }
      const Eigen::Vector2d centre(origin_x_ + (col + 0.5) * cell_,
                                   origin_y_ + (row + 0.5) * cell_);
      const uint8_t state = static_cast<uint8_t>(exact(centre) ? State::kInside : State::kOutside);
      while (col < width_ && line[col] != static_cast<uint8_t>(State::kUnknown))
        line[col++] = state;
    }
  }
}

// Marks every cell the edge a-b comes within a thousandth of a cell of, column by
// column: in each column's slab the edge spans a y interval.
void RegionMask::mark_edge(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const double eps = 1e-3 * cell_;
  const double x_lo = std::min(a.x(), b.x());
  const double x_hi = std::max(a.x(), b.x());
  const auto clamp_index = [](double f, int size) {
    return static_cast<int>(std::clamp(std::floor(f), 0.0, static_cast<double>(size - 1)));
  };
  const int col_lo = clamp_index((x_lo - eps - origin_x_) * inv_cell_, width_);
  const int col_hi = clamp_index((x_hi + eps - origin_x_) * inv_cell_, width_);
  const double dx = b.x() - a.x();
  for (int col = col_lo; col <= col_hi; ++col) {
    const double slab_lo = std::max(origin_x_ + col * cell_ - eps, x_lo);
    const double slab_hi = std::min(origin_x_ + (col + 1) * cell_ + eps, x_hi);
    double y0 = a.y();
    double y1 = b.y();
    if (dx != 0.0) {
      const double slope = (b.y() - a.y()) / dx;
      y0 = a.y() + (slab_lo - a.x()) * slope;
      y1 = a.y() + (slab_hi - a.x()) * slope;
    }
    const int row_lo = clamp_index((std::min(y0, y1) - eps - origin_y_) * inv_cell_, height_);
    const int row_hi = clamp_index((std::max(y0, y1) + eps - origin_y_) * inv_cell_, height_);
    for (int row = row_lo; row <= row_hi; ++row) {
      cells_[static_cast<size_t>(row) * static_cast<size_t>(width_) + static_cast<size_t>(col)] =
          static_cast<uint8_t>(State::kUnknown);
    }
  }
}

}  // namespace psoloc
