#include "core/sim/worlds/worlds.h"

namespace psoloc {

// Walls: a 14 x 5 m room whose bottom wall has two identical alcoves, 1.2 m wide
// and 0.6 m deep, 3.2 m apart (x 5.0-6.2 and 8.2-9.4). The robot starts 2.6 m in
// front of the first alcove, facing it, and drives up to it: all along, a
// short-range sensor sees what it would see in front of the second one (both side
// walls are more than 5 m away), and the half turn of the room is a look-alike
// wherever only plain walls are in view. A wide laser that sees the end walls
// tells them apart at once. The path turns west, where the end wall and the first
// alcove come into view together, loops along the top wall and ends facing the
// second alcove.
World twin_alcoves_world() {
  World world;
  world.name = "twin_alcoves";
  world.summary = "14 x 5 m room with two identical alcoves 3.2 m apart along one wall";
  world.map.polygons.push_back({
      {0.0, 0.0},
      {5.0, 0.0},
      {5.0, -0.6},
      {6.2, -0.6},
      {6.2, 0.0},
      {8.2, 0.0},
      {8.2, -0.6},
      {9.4, -0.6},
      {9.4, 0.0},
      {14.0, 0.0},
      {14.0, 5.0},
      {0.0, 5.0},
  });
  world.waypoints = {
      {5.6, 2.6, deg_to_rad(-90.0)}, {5.6, 1.1, deg_to_rad(-90.0)}, {5.6, 1.1, deg_to_rad(180.0)},
      {2.5, 1.1, deg_to_rad(180.0)}, {1.5, 2.2, deg_to_rad(90.0)},  {2.5, 3.6, deg_to_rad(0.0)},
      {7.5, 3.6, deg_to_rad(0.0)},   {8.8, 2.4, deg_to_rad(-90.0)}, {8.8, 1.1, deg_to_rad(-90.0)},
  };
  const double pitch = 3.2;
  const Pose2 half_turn(14.0, 5.0, kPi);  // about the room's centre (7, 2.5)
  world.twins = {{pitch, 0.0, 0.0},
                 {-pitch, 0.0, 0.0},
                 half_turn,
                 Pose2(pitch, 0.0, 0.0) * half_turn,
                 Pose2(-pitch, 0.0, 0.0) * half_turn};
  return world;
}

}  // namespace psoloc
