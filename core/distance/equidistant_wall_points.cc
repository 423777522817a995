#include "core/distance/equidistant_wall_points.h"

#include <cmath>
#include <string>

#include "core/distance/exact_segment_distance.h"

namespace psoloc {

constexpr double kIndexMarginM = 1.0;  // see exact_segment_distance.cc

void append_wall_points(const Segment& wall, double spacing_m, std::vector<Eigen::Vector2d>* out) {
  const int intervals = std::max(1, static_cast<int>(std::ceil(wall.length() / spacing_m - 1e-9)));
  for (int k = 0; k <= intervals; ++k) {
    out->push_back(wall.a + (wall.b - wall.a) * (static_cast<double>(k) / intervals));
  }
}

Result<std::unique_ptr<EquidistantWallPoints>> EquidistantWallPoints::build(
    const Map& map, double point_spacing_m) {
  if (!(std::isfinite(point_spacing_m) && point_spacing_m > 0.0)) {
    return make_error("point_spacing_m: must be a finite number > 0, is " +
                      std::to_string(point_spacing_m));
  }
  if (Status status = validate(map); !status.ok()) return make_error("map: " + status.error());
  std::vector<Eigen::Vector2d> points;
  std::vector<Segment> prims;
  std::vector<int> intervals;  // per wall: its points are a + k/n (b - a)
  if (const auto* walls = std::get_if<WallMap>(&map)) {
    double count = 0.0;
    prims = walls->walls();
    for (const Segment& wall : prims) count += std::ceil(wall.length() / point_spacing_m) + 1.0;
    if (count > static_cast<double>(kMaxPoints)) {
      return make_error("point_spacing_m: " + std::to_string(point_spacing_m) + " m gives " +
                        std::to_string(count) + " wall points, more than the cap of " +
                        std::to_string(kMaxPoints));
    }
    for (const Segment& wall : prims) {
      const size_t before = points.size();
      append_wall_points(wall, point_spacing_m, &points);
      intervals.push_back(static_cast<int>(points.size() - before) - 1);
    }
  } else {
    points = occupied_cell_centers(std::get<OccupancyGrid>(map));
    if (points.empty())
      return make_error("map: the occupancy grid has no occupied cell (no walls)");
    for (const Eigen::Vector2d& p : points) prims.push_back({p, p});
  }
  Eigen::Vector2d lo = points.front();
  Eigen::Vector2d hi = lo;
  for (const Eigen::Vector2d& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const Eigen::Vector2d margin(kIndexMarginM, kIndexMarginM);
  SegmentIndex index(prims, lo - margin, hi + margin, intervals);
  return std::unique_ptr<EquidistantWallPoints>(
      new EquidistantWallPoints(std::move(points), std::move(index)));
}

void EquidistantWallPoints::distances(std::span<const Eigen::Vector2f> points,
                                      std::span<float> out) const {
  const size_t n = points.size() < out.size() ? points.size() : out.size();
  for (size_t i = 0; i < n; ++i) {
    out[i] = static_cast<float>(index_.distance(points[i].cast<double>()));
  }
}

}  // namespace psoloc
