#include "core/sim/world.h"

#include <gtest/gtest.h>

#include "tests/support/pose_matchers.h"

namespace psoloc {
namespace {

using ::psoloc::testing::PoseNear;

// A 10 x 2 m corridor with nothing in it; the robot drives east along its middle.
World plain_corridor() {
  World world;
  world.name = "plain";
  world.map.polygons.push_back({{0.0, 0.0}, {10.0, 0.0}, {10.0, 2.0}, {0.0, 2.0}});
  world.waypoints = {{2.0, 1.0, 0.0}, {8.0, 1.0, 0.0}, {8.0, 1.0, kPi / 2.0}};
  world.max_step_m = 0.2;
  world.max_step_rad = 0.25;
  return world;
}

TEST(World, PathStepsAreEvenAndWithinTheStepLimits) {
  const World world = plain_corridor();
  const std::vector<Pose2> steps = world_path_steps(world);
  ASSERT_EQ(steps.size(), 1u + 30u + 7u);  // 6 m / 0.2 m, then 90 deg / 0.25 rad rounded up
  EXPECT_THAT(steps.front(), PoseNear(world.waypoints[0], 1e-12, 1e-12));
  EXPECT_THAT(steps[30], PoseNear(world.waypoints[1], 1e-12, 1e-12));
  EXPECT_THAT(steps.back(), PoseNear(world.waypoints[2], 1e-12, 1e-12));
  for (size_t i = 1; i < steps.size(); ++i) {
    const Pose2 d = Pose2::between(steps[i - 1], steps[i]);
    EXPECT_LE(d.translation_norm(), world.max_step_m + 1e-12);
    EXPECT_LE(std::abs(d.theta), world.max_step_rad + 1e-12);
  }
}

TEST(World, LookAlikesNeedTheSameReadings) {
  const World world = plain_corridor();
  const LidarLayout pepper = pepper_lidar_layout();
  // 1 m along the corridor, both more than 5 m from its ends: the same view.
  EXPECT_TRUE(scans_look_alike(world, pepper, {3.0, 1.0, 0.0}, {4.0, 1.0, 0.0}));
  // Near the east end the front laser sees the end wall.
  EXPECT_FALSE(scans_look_alike(world, pepper, {4.0, 1.0, 0.0}, {7.0, 1.0, 0.0}));
  // Off the centre line the side walls are at other ranges.
  EXPECT_FALSE(scans_look_alike(world, pepper, {4.0, 1.0, 0.0}, {4.0, 0.7, 0.0}));
}

TEST(World, FirstUniqueStepIsWhenTheLastTwinIsRuledOut) {
  World world = plain_corridor();
  const LidarLayout pepper = pepper_lidar_layout();
  EXPECT_EQ(first_unique_step(world, pepper), 0u);  // no twins: unique from the start

  // A 1 m shift east: ruled out once the twin sees the east wall and the truth
  // does not, which comes earlier than any end wall for the truth.
  world.twins = {{1.0, 0.0, 0.0}};
  const std::optional<size_t> shifted = first_unique_step(world, pepper);
  ASSERT_TRUE(shifted.has_value());
  EXPECT_GT(*shifted, 0u);
  const std::vector<Pose2> steps = world_path_steps(world);
  EXPECT_TRUE(
      scans_look_alike(world, pepper, steps[*shifted - 1], world.twins[0] * steps[*shifted - 1]));
  EXPECT_FALSE(scans_look_alike(world, pepper, steps[*shifted], world.twins[0] * steps[*shifted]));

  // A twin that leaves the free space is ruled out there: 9 m east is outside at once.
  world.twins = {{9.0, 0.0, 0.0}};
  EXPECT_EQ(first_unique_step(world, pepper), 0u);

  // The half turn of a plain rectangle is never ruled out.
  world.twins = {{10.0, 2.0, kPi}};
  EXPECT_FALSE(first_unique_step(world, pepper).has_value());
}

TEST(World, ValidateNamesTheStepTooCloseToAWall) {
  World world = plain_corridor();
  EXPECT_TRUE(validate(world).ok()) << validate(world).error();
  world.waypoints.push_back({9.9, 1.0, kPi / 2.0});
  const Status s = validate(world);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().find("world plain"), std::string::npos) << s.error();
  EXPECT_NE(s.error().find("from a wall"), std::string::npos) << s.error();
  world.waypoints = {{11.0, 1.0, 0.0}};
  EXPECT_NE(validate(world).error().find("outside the free space"), std::string::npos);
  world.waypoints.clear();
  EXPECT_FALSE(validate(world).ok());
}

}  // namespace
}  // namespace psoloc
