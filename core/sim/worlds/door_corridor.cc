#include "core/sim/worlds/worlds.h"

namespace psoloc {

// Walls: a 30 x 2 m corridor (x 0-30, y 0-2) with a closed door, recessed 0.25 m
// and 1 m wide, every 3 m on both sides (x 3k+1 to 3k+2, k = 0..9). The door
// pattern repeats under a shift of 3 m and under the half turn about the centre
// (15, 1); only the east end, whose north corner is cut by a 0.7 m chamfer,
// breaks both. The robot starts in the middle, more than 10 m from either end,
// drives east until the end is in view, turns round and comes back a little.
World door_corridor_world() {
  constexpr double kLength = 30.0;
  constexpr double kWidth = 2.0;
  constexpr double kPitch = 3.0;
  constexpr double kDoorWidth = 1.0;
  constexpr double kDoorDepth = 0.25;
  constexpr double kChamfer = 0.7;
  constexpr int kDoors = 10;

  World world;
  world.name = "door_corridor";
  world.summary = "30 m corridor, identical doors every 3 m on both sides, one chamfered end";
  Polygon corridor;
  corridor.emplace_back(0.0, 0.0);
  for (int k = 0; k < kDoors; ++k) {
    const double x0 = kPitch * k + 1.0;
    const double x1 = x0 + kDoorWidth;
    corridor.insert(corridor.end(), {{x0, 0.0}, {x0, -kDoorDepth}, {x1, -kDoorDepth}, {x1, 0.0}});
  }
  corridor.emplace_back(kLength, 0.0);
  corridor.emplace_back(kLength, kWidth - kChamfer);
  corridor.emplace_back(kLength - kChamfer, kWidth);
  for (int k = kDoors - 1; k >= 0; --k) {
    const double x0 = kPitch * k + 1.0;
    const double x1 = x0 + kDoorWidth;
    corridor.insert(
        corridor.end(),
        {{x1, kWidth}, {x1, kWidth + kDoorDepth}, {x0, kWidth + kDoorDepth}, {x0, kWidth}});
  }
  corridor.emplace_back(0.0, kWidth);
  world.map.polygons.push_back(std::move(corridor));

  world.waypoints = {
      {13.5, 1.0, 0.0},
      {25.5, 1.0, 0.0},
      {25.5, 1.0, kPi},
      {21.0, 1.0, kPi},
  };
  const Pose2 half_turn(kLength, kWidth, kPi);
  for (int k = -(kDoors - 1); k <= kDoors - 1; ++k) {
    const Pose2 shift(kPitch * k, 0.0, 0.0);
    if (k != 0) world.twins.push_back(shift);
    world.twins.push_back(shift * half_turn);
  }
  return world;
}

}  // namespace psoloc
