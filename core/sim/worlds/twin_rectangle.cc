#include "core/sim/worlds/worlds.h"

namespace psoloc {

// Walls: one 6 x 4 m rectangle. Its half turn about the centre (3, 2) maps it onto
// itself, so a pose p and (6 - x, 4 - y, theta + 180 deg) see identical scans from
// any sensor: the data can never tell them apart. The path is a loop 1 m from
// the walls.
World twin_rectangle_world() {
  World world;
  world.name = "twin_rectangle";
  world.summary = "6 x 4 m rectangle: every pose has a half-turn twin, never resolved";
  world.map.polygons.push_back({{0.0, 0.0}, {6.0, 0.0}, {6.0, 4.0}, {0.0, 4.0}});
  world.waypoints = {
      {1.0, 1.0, deg_to_rad(0.0)},   {4.5, 1.0, deg_to_rad(0.0)},   {5.0, 1.5, deg_to_rad(90.0)},
      {5.0, 2.5, deg_to_rad(90.0)},  {4.5, 3.0, deg_to_rad(180.0)}, {1.5, 3.0, deg_to_rad(180.0)},
      {1.0, 2.5, deg_to_rad(-90.0)}, {1.0, 1.5, deg_to_rad(-90.0)},
  };
  world.twins = {{6.0, 4.0, kPi}};
  return world;
}

}  // namespace psoloc
