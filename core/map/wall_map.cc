#include "core/map/wall_map.h"

#include <cmath>
#include <limits>
#include <string>

namespace psoloc {

std::vector<Segment> WallMap::walls() const {
  std::vector<Segment> out;
  for (const Polygon& polygon : polygons) {
    for (size_t i = 0; i < polygon.size(); ++i) {
      out.push_back({polygon[i], polygon[(i + 1) % polygon.size()]});
    }
  }
  out.insert(out.end(), segments.begin(), segments.end());
  return out;
}

std::vector<Eigen::Vector2d> WallMap::corners() const {
  std::vector<Eigen::Vector2d> out;
  for (const Polygon& polygon : polygons) out.insert(out.end(), polygon.begin(), polygon.end());
  for (const Segment& s : segments) {
    out.push_back(s.a);
    out.push_back(s.b);
  }
  return out;
}

std::pair<Eigen::Vector2d, Eigen::Vector2d> WallMap::bounds() const {
  const double inf = std::numeric_limits<double>::infinity();
  Eigen::Vector2d lo(inf, inf);
  Eigen::Vector2d hi(-inf, -inf);
  for (const Eigen::Vector2d& c : corners()) {
    lo = lo.cwiseMin(c);
    hi = hi.cwiseMax(c);
  }
  return {lo, hi};
}

OccupancyGrid free_space_of(const OccupancyGrid& grid) {
  OccupancyGrid out = grid;
  for (int row = 0; row < grid.height; ++row) {
    for (int col = 0; col < grid.width; ++col) {
      const size_t i =
          static_cast<size_t>(row) * static_cast<size_t>(grid.width) + static_cast<size_t>(col);
      out.cells[i] = grid.is_free(col, row) ? OccupancyGrid::kFree : OccupancyGrid::kUnknown;
    }
  }
  return out;
}

namespace {

std::string check_point(const Eigen::Vector2d& p, const std::string& field) {
  if (!std::isfinite(p.x())) return field + ".x is not finite";
  if (!std::isfinite(p.y())) return field + ".y is not finite";
  return {};
}

}  // namespace

Status validate(const WallMap& map) {
  if (map.polygons.empty() && map.segments.empty()) {
    return make_error("wall map has no walls (polygons and segments are both empty)");
  }
  for (size_t i = 0; i < map.polygons.size(); ++i) {
    const Polygon& polygon = map.polygons[i];
    const std::string name = "polygons[" + std::to_string(i) + "]";
    if (polygon.size() < 3) {
      return make_error(name + ": a polygon needs at least 3 corners, has " +
                        std::to_string(polygon.size()));
    }
    for (size_t k = 0; k < polygon.size(); ++k) {
      const std::string field = name + "[" + std::to_string(k) + "]";
      if (auto problem = check_point(polygon[k], field); !problem.empty()) {
        return make_error(problem);
      }
    }
    for (size_t k = 0; k < polygon.size(); ++k) {
      const size_t next = (k + 1) % polygon.size();
      if (polygon[k] == polygon[next]) {
        return make_error(name + ": zero-length wall between corners " + std::to_string(k) +
                          " and " + std::to_string(next));
      }
    }
  }
  for (size_t i = 0; i < map.segments.size(); ++i) {
    const std::string name = "segments[" + std::to_string(i) + "]";
    const Segment& s = map.segments[i];
    if (auto problem = check_point(s.a, name + "[0]"); !problem.empty()) return make_error(problem);
    if (auto problem = check_point(s.b, name + "[1]"); !problem.empty()) return make_error(problem);
    if (s.a == s.b) return make_error(name + ": zero-length wall");
  }
  if (map.free_space) {
    if (Status s = validate(*map.free_space); !s.ok())
      return make_error("free_space: " + s.error());
    bool any_free = false;
    for (int row = 0; row < map.free_space->height && !any_free; ++row) {
      for (int col = 0; col < map.free_space->width && !any_free; ++col) {
        any_free = map.free_space->is_free(col, row);
      }
    }
    if (!any_free) return make_error("free_space: no free cell (the robot could be nowhere)");
  }
  return Status::Ok();
}

}  // namespace psoloc
