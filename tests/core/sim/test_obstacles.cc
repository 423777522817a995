#include "core/sim/obstacles.h"

#include <gtest/gtest.h>

#include <cmath>

namespace psoloc {
namespace {

TEST(Obstacles, NamesRoundTrip) {
  for (const ObstacleKind kind :
       {ObstacleKind::kNone, ObstacleKind::kMinor, ObstacleKind::kMedium, ObstacleKind::kMajor}) {
    const Result<ObstacleKind> parsed = obstacle_kind_by_name(obstacle_kind_name(kind));
    ASSERT_TRUE(parsed.ok());
    EXPECT_EQ(*parsed, kind);
  }
  EXPECT_FALSE(obstacle_kind_by_name("huge").ok());
}

TEST(Obstacles, NoneAddsNothing) {
  RayWorld world;
  add_obstacle(world, ObstacleKind::kNone, Pose2(), 1.0);
  EXPECT_TRUE(world.segments.empty());
  EXPECT_TRUE(world.circles.empty());
}

// The near face is `distance` ahead of the robot, whatever the robot's pose.
TEST(Obstacles, NearFaceAtTheGivenDistanceAhead) {
  const Pose2 robot(1.0, 2.0, 0.7);
  for (const double distance : {0.5, 1.5, 3.0}) {
    RayWorld major;
    add_obstacle(major, ObstacleKind::kMajor, robot, distance);
    EXPECT_EQ(major.segments.size(), 4u);
    EXPECT_NEAR(cast_ray(major, robot.translation(), robot.theta, 10.0), distance, 1e-9);
    // 0.5 m wide: a beam 0.2 m to the side still hits, 0.3 m misses.
    const Eigen::Vector2d side = robot * Eigen::Vector2d(0.0, 0.2);
    EXPECT_NEAR(cast_ray(major, side, robot.theta, 10.0), distance, 1e-9);
    EXPECT_TRUE(std::isinf(cast_ray(major, robot * Eigen::Vector2d(0.0, 0.3), robot.theta, 10.0)));

    RayWorld feet;
    add_obstacle(feet, ObstacleKind::kMedium, robot, distance);
    EXPECT_EQ(feet.segments.size(), 8u);
    EXPECT_TRUE(std::isinf(cast_ray(feet, robot.translation(), robot.theta, 10.0)));  // the gap
    EXPECT_NEAR(cast_ray(feet, robot * Eigen::Vector2d(0.0, 0.1), robot.theta, 10.0), distance,
                1e-9);

    RayWorld legs;
    add_obstacle(legs, ObstacleKind::kMinor, robot, distance);
    ASSERT_EQ(legs.circles.size(), 4u);
    EXPECT_NEAR(cast_ray(legs, robot * Eigen::Vector2d(0.0, 0.2), robot.theta, 10.0), distance,
                1e-9);
    EXPECT_DOUBLE_EQ(legs.circles[0].radius_m, 0.02);
  }
}

}  // namespace
}  // namespace psoloc
