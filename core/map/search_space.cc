#include "core/map/search_space.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "core/map/polygon.h"
#include "core/map/region_mask.h"

namespace psoloc {
namespace {

// Rejection sampling tries this many points of the bounding box before falling back
// to scanline sampling (only a sliver-shaped free space gets there).
constexpr int kMaxRejectionAttempts = 1000;
constexpr int kMaxScanlineAttempts = 1000;

class WallMapSearchSpace final : public SearchSpace {
 public:
  explicit WallMapSearchSpace(const WallMap& map) {
    if (map.polygons.empty()) {
      bounds_ = map.bounds();
      has_outer_ = false;
      area_m2_ = (bounds_.second - bounds_.first).prod();
      return;
    }
    size_t outer = 0;
    for (size_t i = 1; i < map.polygons.size(); ++i) {
      if (std::abs(signed_area(map.polygons[i])) > std::abs(signed_area(map.polygons[outer]))) {
        outer = i;
      }
    }
    outer_ = map.polygons[outer];
    has_outer_ = true;
    area_m2_ = std::abs(signed_area(outer_));
    for (size_t i = 0; i < map.polygons.size(); ++i) {
      if (i == outer) continue;
      holes_.push_back(map.polygons[i]);
      // Subtract a pillar's area only when it stands inside the outer polygon.
      if (point_in_polygon(map.polygons[i].front(), outer_)) {
        area_m2_ -= std::abs(signed_area(map.polygons[i]));
      }
    }
    area_m2_ = std::max(area_m2_, 0.0);
    Eigen::Vector2d lo = outer_.front();
    Eigen::Vector2d hi = lo;
    for (const Eigen::Vector2d& c : outer_) {
      lo = lo.cwiseMin(c);
      hi = hi.cwiseMax(c);
    }
    bounds_ = {lo, hi};
    std::vector<Polygon> boundary = holes_;
    boundary.push_back(outer_);
    mask_ = RegionMask(lo, hi, boundary,
                       [this](const Eigen::Vector2d& p) { return contains_exact(p); });
  }

  bool contains(const Eigen::Vector2d& p) const override {
    if (!has_outer_) {
      return (p.array() >= bounds_.first.array()).all() &&
             (p.array() <= bounds_.second.array()).all();
    }
    switch (mask_.state(p)) {
      case RegionMask::State::kInside:
        return true;
      case RegionMask::State::kOutside:
        return false;
      case RegionMask::State::kUnknown:
        break;
    }
    return contains_exact(p);
  }

  // The crossing-number tests the mask stands in for.
  bool contains_exact(const Eigen::Vector2d& p) const {
    if (!point_in_polygon(p, outer_)) return false;
    for (const Polygon& hole : holes_) {
      if (point_in_polygon(p, hole)) return false;
    }
    return true;
  }

  Eigen::Vector2d sample(Rng& rng) const override {
    const auto& [lo, hi] = bounds_;
    for (int attempt = 0; attempt < kMaxRejectionAttempts; ++attempt) {
      // Drawn one statement at a time: the order of evaluation of function arguments
      // is unspecified (GCC goes right to left, Clang left to right), and the same
      // seed must give the same samples with either compiler. y first, as GCC did.
      const double y = rng.uniform(lo.y(), hi.y());
      const double x = rng.uniform(lo.x(), hi.x());
      Eigen::Vector2d p(x, y);
      if (!has_outer_ || contains(p)) return p;
    }
    // Scanline fallback: a random horizontal line, then a uniform point on its
    // inside part. Always inside, though not uniform over the area any more.
    for (int attempt = 0; attempt < kMaxScanlineAttempts; ++attempt) {
      const double y = rng.uniform(lo.y(), hi.y());
      std::vector<double> xs;
      append_crossings(outer_, y, &xs);
      for (const Polygon& hole : holes_) append_crossings(hole, y, &xs);
      std::sort(xs.begin(), xs.end());
      double inside_length = 0.0;
      for (size_t i = 0; i + 1 < xs.size(); i += 2) inside_length += xs[i + 1] - xs[i];
      if (!(inside_length > 0.0)) continue;
      double u = rng.uniform() * inside_length;
      for (size_t i = 0; i + 1 < xs.size(); i += 2) {
        const double length = xs[i + 1] - xs[i];
        if (u <= length) {
          Eigen::Vector2d p(xs[i] + u, y);
          if (contains(p)) return p;
          break;
        }
        u -= length;
      }
    }
    return 0.5 * (lo + hi);  // degenerate free space: nothing better to offer
  }

  std::pair<Eigen::Vector2d, Eigen::Vector2d> bounds() const override { return bounds_; }
  double area_m2() const override { return area_m2_; }

 private:
  bool has_outer_ = false;
  Polygon outer_;
  std::vector<Polygon> holes_;
  std::pair<Eigen::Vector2d, Eigen::Vector2d> bounds_;
  double area_m2_ = 0.0;
  RegionMask mask_;  // answers contains() for most points with one byte load

  // Where the horizontal line at y crosses the polygon's edges (half-open in y).
  static void append_crossings(const Polygon& polygon, double y, std::vector<double>* xs) {
    for (size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
      const Eigen::Vector2d& a = polygon[i];
      const Eigen::Vector2d& b = polygon[j];
      if ((a.y() > y) != (b.y() > y)) {
        xs->push_back(a.x() + (y - a.y()) * (b.x() - a.x()) / (b.y() - a.y()));
      }
    }
  }
};

class GridSearchSpace final : public SearchSpace {
 public:
  explicit GridSearchSpace(const OccupancyGrid& grid) : grid_(grid) {
    for (int row = 0; row < grid.height; ++row) {
      for (int col = 0; col < grid.width; ++col) {
        if (grid.is_free(col, row)) free_cells_.push_back(row * grid.width + col);
      }
    }
    if (free_cells_.empty()) {
      bounds_ = grid.bounds();
      return;
    }
    const double inf = std::numeric_limits<double>::infinity();
    Eigen::Vector2d lo(inf, inf);
    Eigen::Vector2d hi(-inf, -inf);
    const double r = grid.resolution_m;
    for (int index : free_cells_) {
      const int col = index % grid.width;
      const int row = index / grid.width;
      for (int dc = 0; dc <= 1; ++dc) {
        for (int dr = 0; dr <= 1; ++dr) {
          const Eigen::Vector2d p = grid.origin * Eigen::Vector2d((col + dc) * r, (row + dr) * r);
          lo = lo.cwiseMin(p);
          hi = hi.cwiseMax(p);
        }
      }
    }
    bounds_ = {lo, hi};
  }

  bool contains(const Eigen::Vector2d& p) const override {
    int col = 0;
    int row = 0;
    return grid_.world_to_cell(p, &col, &row) && grid_.is_free(col, row);
  }

  Eigen::Vector2d sample(Rng& rng) const override {
    if (free_cells_.empty()) return 0.5 * (bounds_.first + bounds_.second);
    const int index = free_cells_[rng.uniform_index(free_cells_.size())];
    const int col = index % grid_.width;
    const int row = index / grid_.width;
    const double r = grid_.resolution_m;
    // Uniform jitter inside the cell, in the grid frame, then into the map frame.
    // One draw per statement (see above), row jitter first as GCC did.
    const double row_jitter = rng.uniform();
    const double col_jitter = rng.uniform();
    const Eigen::Vector2d local((col + col_jitter) * r, (row + row_jitter) * r);
    return grid_.origin * local;
  }

  std::pair<Eigen::Vector2d, Eigen::Vector2d> bounds() const override { return bounds_; }
  double area_m2() const override {
    return static_cast<double>(free_cells_.size()) * grid_.resolution_m * grid_.resolution_m;
  }

 private:
  OccupancyGrid grid_;
  std::vector<int> free_cells_;  // row * width + col of every free cell
  std::pair<Eigen::Vector2d, Eigen::Vector2d> bounds_;
};

}  // namespace

std::unique_ptr<SearchSpace> make_search_space(const Map& map) {
  if (const auto* walls = std::get_if<WallMap>(&map)) {
    if (walls->free_space) return std::make_unique<GridSearchSpace>(*walls->free_space);
    return std::make_unique<WallMapSearchSpace>(*walls);
  }
  return std::make_unique<GridSearchSpace>(std::get<OccupancyGrid>(map));
}

}  // namespace psoloc
