#include "core/sim/worlds/worlds.h"

namespace psoloc {

// Walls: a 14 x 10 m warehouse hall with four identical shelf rows, 0.8 x 6 m and
// 2.8 m apart (x 2.4 + 2.8k to 3.2 + 2.8k, y 2-8, k = 0..3), so the aisles between
// them are 2 m wide at a regular pitch and the ones along the west and east walls
// 2.4 m. The rows are open at both ends to 2 m cross aisles along the south and
// north walls. The shelving repeats under a shift of one pitch and under the half
// turn about the hall's centre (7, 5); only a charging dock against the west wall
// at the north end and a door recessed into the south wall near the east end break
// them. The robot starts in the middle of the centre aisle, drives north along it,
// turns west into the north cross aisle up to the dock, then south along the wall.
World shelf_aisles_world() {
  constexpr double kLength = 14.0;
  constexpr double kWidth = 10.0;
  constexpr double kPitch = 2.8;
  constexpr double kRowDepth = 0.8;
  constexpr double kFirstRow = 2.4;
  constexpr double kRowSouth = 2.0;
  constexpr double kRowNorth = 8.0;
  constexpr int kRows = 4;

  World world;
  world.name = "shelf_aisles";
  world.summary = "14 x 10 m warehouse: four identical shelf rows 2.8 m apart, one dock, one door";
  world.map.polygons.push_back({
      {0.0, 0.0},
      {11.8, 0.0},
      {11.8, -0.25},  // door, 1 m wide
      {12.8, -0.25},
      {12.8, 0.0},
      {kLength, 0.0},
      {kLength, kWidth},
      {0.0, kWidth},
      {0.0, 9.7},
      {0.4, 9.7},  // charging dock, 0.4 x 0.6 m
      {0.4, 9.1},
      {0.0, 9.1},
  });
  for (int k = 0; k < kRows; ++k) {
    const double x0 = kFirstRow + kPitch * k;
    const double x1 = x0 + kRowDepth;
    world.map.polygons.push_back(
        {{x0, kRowSouth}, {x1, kRowSouth}, {x1, kRowNorth}, {x0, kRowNorth}});
  }

  world.waypoints = {
      {7.0, 5.0, deg_to_rad(90.0)},  {7.0, 9.0, deg_to_rad(90.0)},  {7.0, 9.0, deg_to_rad(180.0)},
      {1.2, 9.0, deg_to_rad(180.0)}, {1.2, 9.0, deg_to_rad(-90.0)}, {1.2, 5.0, deg_to_rad(-90.0)},
  };
  // From the centre aisle one pitch either way lands in an identical aisle; two
  // pitches land in a wall aisle, 0.4 m wider, which even Pepper's side lasers see.
  const Pose2 half_turn(kLength, kWidth, kPi);
  for (const double shift : {-kPitch, 0.0, kPitch}) {
    if (shift != 0.0) world.twins.push_back({shift, 0.0, 0.0});
    world.twins.push_back(Pose2(shift, 0.0, 0.0) * half_turn);
  }
  return world;
}

}  // namespace psoloc
