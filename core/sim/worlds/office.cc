#include "core/sim/worlds/worlds.h"

namespace psoloc {

// Walls: an 18 x 9 m floor. Along the north side, four identical 4.5 x 4 m rooms
// (x 0-4.5, 4.5-9, 9-13.5, 13.5-18; y 5-9), each with a 1 m door in the middle of
// its south wall; the walls between rooms are single lines, so the rooms are
// exact copies shifted by 4.5 m. A 2 m corridor (y 3-5) runs in front of them;
// its south wall opens at x 8.5-10 into an open-plan lab (y 0-3) that has what
// the rooms lack: a 0.6 m square pillar, a cabinet against the south wall and a
// chamfered south-east corner. From inside a room even a wide laser sees only the
// room and, through its door, plain corridor wall; the robot starts there, drives
// out, along the corridor, through the opening and up to the pillar.
World office_world() {
  World world;
  world.name = "office";
  world.summary = "18 x 9 m office: four identical rooms off a corridor, a lab with a pillar";
  world.map.polygons.push_back({
      {0.0, 0.0},
      {2.0, 0.0},
      {2.0, 0.5},  // cabinet, 1.2 x 0.5 m
      {3.2, 0.5},
      {3.2, 0.0},
      {17.2, 0.0},
      {18.0, 0.8},  // chamfered corner
      {18.0, 9.0},
      {0.0, 9.0},
  });
  world.map.polygons.push_back({{12.7, 1.2}, {13.3, 1.2}, {13.3, 1.8}, {12.7, 1.8}});  // pillar
  constexpr double kRoomWidth = 4.5;
  constexpr double kDoorHalfWidth = 0.5;
  double x = 0.0;
  for (int room = 0; room < 4; ++room) {
    const double door = kRoomWidth * room + kRoomWidth / 2.0;
    world.map.segments.push_back({{x, 5.0}, {door - kDoorHalfWidth, 5.0}});
    x = door + kDoorHalfWidth;
    if (room > 0)
      world.map.segments.push_back({{kRoomWidth * room, 5.0}, {kRoomWidth * room, 9.0}});
  }
  world.map.segments.push_back({{x, 5.0}, {18.0, 5.0}});
  world.map.segments.push_back({{0.0, 3.0}, {8.5, 3.0}});  // corridor / lab, opening 8.5-10
  world.map.segments.push_back({{10.0, 3.0}, {18.0, 3.0}});

  world.waypoints = {
      {6.75, 7.6, deg_to_rad(-90.0)}, {6.75, 4.0, deg_to_rad(-90.0)},
      {6.75, 4.0, deg_to_rad(0.0)},   {9.25, 4.0, deg_to_rad(0.0)},
      {9.25, 4.0, deg_to_rad(-90.0)}, {9.25, 1.6, deg_to_rad(-90.0)},
      {9.25, 1.6, deg_to_rad(0.0)},   {11.6, 1.5, deg_to_rad(0.0)},
  };
  for (int k = -3; k <= 3; ++k) {
    if (k != 0) world.twins.push_back({kRoomWidth * k, 0.0, 0.0});
  }
  return world;
}

}  // namespace psoloc
