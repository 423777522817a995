#include "core/map/occupancy_grid.h"

#include <cmath>
#include <limits>
#include <string>

namespace psoloc {

Eigen::Vector2d OccupancyGrid::cell_center(int col, int row) const {
  const Eigen::Vector2d local((col + 0.5) * resolution_m, (row + 0.5) * resolution_m);
  return origin * local;
}

bool OccupancyGrid::world_to_cell(const Eigen::Vector2d& p, int* col, int* row) const {
  const Eigen::Vector2d local = origin.inverse() * p;
  const double fc = std::floor(local.x() / resolution_m);
  const double fr = std::floor(local.y() / resolution_m);
  if (!(fc >= 0.0 && fc < width && fr >= 0.0 && fr < height)) return false;  // NaN-safe
  *col = static_cast<int>(fc);
  *row = static_cast<int>(fr);
  return true;
}

std::pair<Eigen::Vector2d, Eigen::Vector2d> OccupancyGrid::bounds() const {
  const double w = width * resolution_m;
  const double h = height * resolution_m;
  Eigen::Vector2d lo = origin * Eigen::Vector2d(0.0, 0.0);
  Eigen::Vector2d hi = lo;
  for (const Eigen::Vector2d& c :
       {Eigen::Vector2d(w, 0.0), Eigen::Vector2d(0.0, h), Eigen::Vector2d(w, h)}) {
    const Eigen::Vector2d p = origin * c;
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return {lo, hi};
}

std::vector<Eigen::Vector2d> occupied_cell_centers(const OccupancyGrid& grid) {
  std::vector<Eigen::Vector2d> out;
  for (int row = 0; row < grid.height; ++row) {
    for (int col = 0; col < grid.width; ++col) {
      if (grid.is_occupied(col, row)) out.push_back(grid.cell_center(col, row));
    }
  }
  return out;
}

Status validate(const OccupancyGrid& grid) {
  if (grid.width <= 0) return make_error("width: must be > 0, is " + std::to_string(grid.width));
  if (grid.height <= 0) {
    return make_error("height: must be > 0, is " + std::to_string(grid.height));
  }
  if (static_cast<int64_t>(grid.width) * grid.height > (int64_t{1} << 31)) {
    return make_error("width * height: grid too large (" + std::to_string(grid.width) + " x " +
                      std::to_string(grid.height) + ")");
  }
  if (!(std::isfinite(grid.resolution_m) && grid.resolution_m > 0.0)) {
    return make_error("resolution: must be a finite number > 0");
  }
  if (!std::isfinite(grid.origin.x) || !std::isfinite(grid.origin.y) ||
      !std::isfinite(grid.origin.theta)) {
    return make_error("origin: must be finite");
  }
  const size_t expected = static_cast<size_t>(grid.width) * static_cast<size_t>(grid.height);
  if (grid.cells.size() != expected) {
    return make_error("cells: size " + std::to_string(grid.cells.size()) +
                      " != width * height = " + std::to_string(expected));
  }
  for (size_t i = 0; i < grid.cells.size(); ++i) {
    const int v = grid.cells[i];
    if (v < -1 || v > 100) {
      return make_error("cells[" + std::to_string(i) + "]: value " + std::to_string(v) +
                        " is not -1 (unknown) or 0..100");
    }
  }
  if (!(grid.free_threshold >= 0 && grid.free_threshold < grid.occupied_threshold &&
        grid.occupied_threshold <= 100)) {
    return make_error("free_threshold/occupied_threshold: need 0 <= free (" +
                      std::to_string(grid.free_threshold) + ") < occupied (" +
                      std::to_string(grid.occupied_threshold) + ") <= 100");
  }
  return Status::Ok();
}

}  // namespace psoloc
