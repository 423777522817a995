#include "core/distance/exact_segment_distance.h"

namespace psoloc {

// How far past the walls the bucket grid's candidate lists reach; farther queries
// are still exact, through the slower ring search.
constexpr double kIndexMarginM = 1.0;

std::vector<Segment> wall_primitives(const Map& map) {
  if (const auto* walls = std::get_if<WallMap>(&map)) return walls->walls();
  std::vector<Segment> out;
  for (const Eigen::Vector2d& c : occupied_cell_centers(std::get<OccupancyGrid>(map))) {
    out.push_back({c, c});
  }
  return out;
}

Result<std::unique_ptr<ExactSegmentDistance>> ExactSegmentDistance::build(const Map& map) {
  if (Status status = validate(map); !status.ok()) return make_error("map: " + status.error());
  std::vector<Segment> walls = wall_primitives(map);
  if (walls.empty()) return make_error("map: the occupancy grid has no occupied cell (no walls)");
  Eigen::Vector2d lo = walls.front().a;
  Eigen::Vector2d hi = lo;
  for (const Segment& s : walls) {
    lo = lo.cwiseMin(s.a).cwiseMin(s.b);
    hi = hi.cwiseMax(s.a).cwiseMax(s.b);
  }
  const Eigen::Vector2d margin(kIndexMarginM, kIndexMarginM);
  return std::unique_ptr<ExactSegmentDistance>(
      new ExactSegmentDistance(SegmentIndex(walls, lo - margin, hi + margin)));
}

void ExactSegmentDistance::distances(std::span<const Eigen::Vector2f> points,
                                     std::span<float> out) const {
  const size_t n = points.size() < out.size() ? points.size() : out.size();
  for (size_t i = 0; i < n; ++i) {
    out[i] = static_cast<float>(index_.distance(points[i].cast<double>()));
  }
}

}  // namespace psoloc
