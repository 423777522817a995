// through_wall_share: a beam that ends on the first wall along its ray is
// consistent; one whose ray crosses a wall before its end is not.

#include "core/localize/free_space_check.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "core/map/map.h"

namespace psoloc {
namespace {

// A 10 x 4 m room split at x = 5 by a wall from y = 0 to y = 3 (a door above it).
std::unique_ptr<NearestWallDistance> split_room() {
  WallMap map;
  map.polygons.push_back({{0, 0}, {10, 0}, {10, 4}, {0, 4}});
  map.segments = {{{5, 0}, {5, 3}}};
  Result<std::unique_ptr<NearestWallDistance>> made =
      make_nearest_wall_distance(Map(map), DistanceConfig{});
  EXPECT_TRUE(made.ok()) << made.error();
  return std::move(made).value();
}

BeamRay beam_to(float x, float y) { return {Eigen::Vector2f(0, 0), Eigen::Vector2f(x, y)}; }

TEST(FreeSpaceCheck, BeamsEndingOnTheFirstWallAreConsistent) {
  const auto distance = split_room();
  // From (2, 1.5): the split wall 3 m ahead, the room's walls to the sides.
  const Pose2 pose(2.0, 1.5, 0.0);
  const std::vector<BeamRay> beams = {beam_to(3.0f, 0.0f), beam_to(0.0f, 2.5f),
                                      beam_to(0.0f, -1.5f), beam_to(-2.0f, 0.0f)};
  EXPECT_DOUBLE_EQ(through_wall_share(beams, pose, *distance, FreeSpaceCheck{}), 0.0);
}

TEST(FreeSpaceCheck, ABeamThroughAWallIsCounted) {
  const auto distance = split_room();
  // The same four readings from (4, 1.5): the first one now ends at x = 7 in the
  // other half, its ray crossing the split wall at x = 5.
  const std::vector<BeamRay> beams = {beam_to(3.0f, 0.0f), beam_to(0.0f, 2.5f),
                                      beam_to(0.0f, -1.5f), beam_to(-2.0f, 0.0f)};
  EXPECT_DOUBLE_EQ(through_wall_share(beams, Pose2(4.0, 1.5, 0.0), *distance, FreeSpaceCheck{}),
                   0.25);
}

TEST(FreeSpaceCheck, AShortReadingInFreeSpaceIsNoCrossing) {
  const auto distance = split_room();
  // An obstacle the map does not hold, 1 m ahead of a wall 3 m away.
  const std::vector<BeamRay> beams = {beam_to(2.0f, 0.0f)};
  EXPECT_DOUBLE_EQ(through_wall_share(beams, Pose2(2.0, 1.5, 0.0), *distance, FreeSpaceCheck{}),
                   0.0);
}

TEST(FreeSpaceCheck, TheLasersOriginIsWhereTheRayStarts) {
  const auto distance = split_room();
  // A laser mounted 1.5 m ahead of the robot centre at (3.5, 1.5): its 1 m reading
  // ends at x = 5, on the wall, and crosses nothing; from the centre it would.
  const std::vector<BeamRay> beams = {{Eigen::Vector2f(1.5f, 0.0f), Eigen::Vector2f(2.5f, 0.0f)}};
  EXPECT_DOUBLE_EQ(through_wall_share(beams, Pose2(2.5, 1.5, 0.0), *distance, FreeSpaceCheck{}),
                   0.0);
  const std::vector<BeamRay> through = {{Eigen::Vector2f(1.5f, 0.0f), Eigen::Vector2f(4.5f, 0.0f)}};
  EXPECT_DOUBLE_EQ(through_wall_share(through, Pose2(2.5, 1.5, 0.0), *distance, FreeSpaceCheck{}),
                   1.0);
}

TEST(FreeSpaceCheck, EachBeamSaysWhetherItCrosses) {
  // crosses_wall() is through_wall_share()'s test of one beam: from (4, 1.5) the
  // beam 3 m ahead passes the split wall at 1 m, the one to the floor does not.
  const auto distance = split_room();
  const Pose2 pose(4.0, 1.5, 0.0);
  EXPECT_TRUE(crosses_wall(beam_to(3.0f, 0.0f), pose, *distance, FreeSpaceCheck{}));
  EXPECT_FALSE(crosses_wall(beam_to(0.0f, -1.5f), pose, *distance, FreeSpaceCheck{}));
  EXPECT_FALSE(crosses_wall(beam_to(1.0f, 0.0f), pose, *distance, FreeSpaceCheck{}));
}

TEST(FreeSpaceCheck, ARaysDepthBehindAWallIsHowFarItEndsPastTheWallItCrossed) {
  const auto distance = split_room();
  const Pose2 pose(4.0, 1.5, 0.0);
  // Through the split wall at x = 5 to x = 7: 2 m behind it, however near the end
  // lies to the room's other walls.
  EXPECT_NEAR(depth_behind_wall(beam_to(3.0f, 0.0f), pose, *distance, FreeSpaceCheck{}), 2.0, 0.05);
  // Through it near the room's floor (y = 0.2): the end is 0.2 m from the floor but
  // 1 m behind the wall the ray crossed.
  EXPECT_NEAR(depth_behind_wall(beam_to(2.0f, -1.3f), pose, *distance, FreeSpaceCheck{}),
              std::hypot(2.0, 1.3) * 0.5, 0.05);
  // Ending on a wall, short of one, or grazing one to its end: no depth.
  EXPECT_EQ(depth_behind_wall(beam_to(1.0f, 0.0f), pose, *distance, FreeSpaceCheck{}), 0.0);
  EXPECT_EQ(depth_behind_wall(beam_to(0.5f, 0.0f), pose, *distance, FreeSpaceCheck{}), 0.0);
  EXPECT_EQ(depth_behind_wall(beam_to(0.0f, -1.5f), pose, *distance, FreeSpaceCheck{}), 0.0);
  EXPECT_EQ(depth_behind_wall(beam_to(-3.9f, -1.45f), pose, *distance, FreeSpaceCheck{}), 0.0);
  // Through the door above the split wall (x = 5 at y = 3.5): nothing crossed.
  EXPECT_EQ(depth_behind_wall(beam_to(1.2f, 2.4f), pose, *distance, FreeSpaceCheck{}), 0.0);
}

TEST(FreeSpaceCheck, NoBeamsIsNoCrossing) {
  const auto distance = split_room();
  EXPECT_DOUBLE_EQ(through_wall_share({}, Pose2(), *distance, FreeSpaceCheck{}), 0.0);
}

// A 4 x 4 m grid of `resolution` with a diagonal wall of single occupied cells,
// corner to corner: a ray may cross it between two diagonal neighbours.
OccupancyGrid diagonal_wall(double resolution) {
  OccupancyGrid grid;
  grid.resolution_m = resolution;
  grid.width = static_cast<int>(std::lround(4.0 / resolution));
  grid.height = grid.width;
  grid.cells.assign(static_cast<size_t>(grid.width) * grid.height, OccupancyGrid::kFree);
  for (int k = 0; k < grid.width; ++k) grid.cells[static_cast<size_t>(k) * grid.width + k] = 100;
  return grid;
}

TEST(FreeSpaceCheck, TheTouchDistanceFollowsTheGridResolution) {
  for (const double resolution : {0.05, 0.1, 0.2}) {
    const Map map(diagonal_wall(resolution));
    const FreeSpaceCheck check = free_space_check_for(map, DistanceConfig{});
    EXPECT_NEAR(check.touch_m, resolution * std::sqrt(0.5), 1e-12) << resolution;
  }
  // A wall map has no cells: the distance structure's sampling decides.
  WallMap walls;
  walls.polygons.push_back({{0, 0}, {4, 0}, {4, 4}, {0, 4}});
  DistanceConfig field;
  field.field_resolution_m = 0.04;
  EXPECT_NEAR(free_space_check_for(Map(walls), field).touch_m, 0.04 * std::sqrt(0.5), 1e-12);
  DistanceConfig points;
  points.mode = DistanceMode::kEquidistantPoints;
  points.point_spacing_m = 0.01;
  EXPECT_NEAR(free_space_check_for(Map(walls), points).touch_m, 0.005, 1e-12);
}

TEST(FreeSpaceCheck, ARayThroughACoarseGridsDiagonalWallIsCounted) {
  // 10 cm cells: a horizontal ray through the corner where two wall cells meet
  // passes 5 cm from both centres, past a 5 cm grid's 3.5 cm touch distance.
  const double resolution = 0.1;
  const Map map(diagonal_wall(resolution));
  auto distance = make_nearest_wall_distance(map, DistanceConfig{});
  ASSERT_TRUE(distance.ok()) << distance.error();
  // From (0.5, 2.0) to (3.5, 2.0): the wall runs through (2.0, 2.0), a cell corner.
  const std::vector<BeamRay> beams{beam_to(3.0f, 0.0f)};
  const Pose2 pose(0.5, 2.0, 0.0);
  EXPECT_DOUBLE_EQ(through_wall_share(beams, pose, **distance, free_space_check_for(map, {})), 1.0);
  EXPECT_DOUBLE_EQ(through_wall_share(beams, pose, **distance, FreeSpaceCheck{}), 0.0)
      << "the 5 cm grid's touch distance lets the ray slip through";
}

}  // namespace
}  // namespace psoloc
