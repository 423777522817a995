// through_wall_share: a beam that ends on the first wall along its ray is
// consistent; one whose ray crosses a wall before its end is not.

#include "core/localize/free_space_check.h"

#include <gtest/gtest.h>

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

TEST(FreeSpaceCheck, NoBeamsIsNoCrossing) {
  const auto distance = split_room();
  EXPECT_DOUBLE_EQ(through_wall_share({}, Pose2(), *distance, FreeSpaceCheck{}), 0.0);
}

}  // namespace
}  // namespace psoloc
