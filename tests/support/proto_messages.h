#pragma once

// Small psoloc.v1 messages the wire, server and client tests share: a wall room, a
// grid, a one-laser scan. Generated proto types only (no server, no SDK).

#include <string>
#include <utility>
#include <vector>

#include "psoloc/v1/map_service.pb.h"
#include "psoloc/v1/types.pb.h"

namespace psoloc::testing {

// A 4 x 3 m room as a wall map named `name`.
inline v1::Map room_map(const std::string& name = "room") {
  v1::Map map;
  map.set_name(name);
  v1::Polygon* polygon = map.mutable_walls()->add_polygons();
  for (auto [x, y] : std::vector<std::pair<double, double>>{{0, 0}, {4, 0}, {4, 3}, {0, 3}}) {
    v1::Point2* p = polygon->add_corners();
    p->set_x(x);
    p->set_y(y);
  }
  return map;
}

// A 3 x 4 grid map (12 cells), all free but a wall row.
inline v1::Map grid_map(const std::string& name = "grid") {
  v1::Map map;
  map.set_name(name);
  v1::OccupancyGrid* grid = map.mutable_grid();
  grid->set_width(3);
  grid->set_height(4);
  grid->set_resolution(0.05);
  std::string cells(12, '\0');
  for (int i = 9; i < 12; ++i) cells[static_cast<size_t>(i)] = static_cast<char>(100);
  grid->set_cells(cells);
  return map;
}

// One laser, n beams over 180 deg, all reading `range`.
inline v1::Scan simple_scan(int beams = 8, float range = 1.5F) {
  v1::Scan scan;
  v1::Laser* laser = scan.add_lasers();
  laser->set_angle_min(-1.5);
  laser->set_angle_increment(3.0 / beams);
  laser->set_range_min(0.1);
  laser->set_range_max(5.0);
  for (int i = 0; i < beams; ++i) laser->add_ranges(range);
  return scan;
}

}  // namespace psoloc::testing
