#include "remote/client_map.h"

#include <variant>

namespace psoloc {

namespace {

client::OccupancyGrid grid_to_client(const OccupancyGrid& grid) {
  client::OccupancyGrid g;
  g.width = static_cast<uint32_t>(grid.width);
  g.height = static_cast<uint32_t>(grid.height);
  g.resolution_m = grid.resolution_m;
  g.origin = {grid.origin.x, grid.origin.y, grid.origin.theta};
  g.cells = grid.cells;
  g.occupied_threshold_pct = static_cast<uint32_t>(grid.occupied_threshold);
  g.free_threshold_pct = static_cast<uint32_t>(grid.free_threshold);
  return g;
}

OccupancyGrid grid_from_client(const client::OccupancyGrid& g) {
  OccupancyGrid grid;
  grid.width = static_cast<int>(g.width);
  grid.height = static_cast<int>(g.height);
  grid.resolution_m = g.resolution_m;
  grid.origin = Pose2(g.origin.x, g.origin.y, g.origin.theta);
  grid.cells = g.cells;
  // 0 on the wire means the server's defaults, which are the core's.
  if (g.occupied_threshold_pct != 0)
    grid.occupied_threshold = static_cast<int>(g.occupied_threshold_pct);
  if (g.free_threshold_pct != 0) grid.free_threshold = static_cast<int>(g.free_threshold_pct);
  return grid;
}

}  // namespace

client::Map to_client(const Map& map, const std::string& name) {
  client::Map out;
  out.name = name;
  const auto point = [](const Eigen::Vector2d& p) { return client::Point2{p.x(), p.y()}; };
  if (const auto* walls = std::get_if<WallMap>(&map)) {
    client::WallMap w;
    for (const Polygon& polygon : walls->polygons) {
      std::vector<client::Point2>& corners = w.polygons.emplace_back();
      for (const Eigen::Vector2d& corner : polygon) corners.push_back(point(corner));
    }
    for (const Segment& s : walls->segments) w.segments.push_back({point(s.a), point(s.b)});
    if (walls->free_space) w.free_space = grid_to_client(*walls->free_space);
    out.content = std::move(w);
    return out;
  }
  out.content = grid_to_client(std::get<OccupancyGrid>(map));
  return out;
}

Result<Map> from_client(const client::Map& map) {
  if (const auto* w = std::get_if<client::WallMap>(&map.content)) {
    WallMap walls;
    for (const std::vector<client::Point2>& polygon : w->polygons) {
      Polygon& corners = walls.polygons.emplace_back();
      for (const client::Point2& p : polygon) corners.emplace_back(p.x, p.y);
    }
    for (const client::WallSegment& s : w->segments) {
      walls.segments.push_back({Eigen::Vector2d(s.a.x, s.a.y), Eigen::Vector2d(s.b.x, s.b.y)});
    }
    if (w->free_space) walls.free_space = grid_from_client(*w->free_space);
    if (Status s = validate(walls); !s.ok()) return make_error(s.error());
    return Map(std::move(walls));
  }
  OccupancyGrid grid = grid_from_client(std::get<client::OccupancyGrid>(map.content));
  if (Status s = validate(grid); !s.ok()) return make_error(s.error());
  return Map(std::move(grid));
}

}  // namespace psoloc
