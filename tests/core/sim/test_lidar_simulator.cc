#include "core/sim/lidar_simulator.h"

#include <gtest/gtest.h>

#include <cmath>

namespace psoloc {
namespace {

// A 4 x 2 m box, corners (0,0)-(4,2).
RayWorld box_world() {
  WallMap map;
  map.polygons.push_back({{0, 0}, {4, 0}, {4, 2}, {0, 2}});
  return RayWorld::from_walls(map);
}

TEST(LidarSimulator, CastRayAgainstHandComputedBox) {
  const RayWorld world = box_world();
  const Eigen::Vector2d o(1.0, 0.5);
  EXPECT_NEAR(cast_ray(world, o, 0.0, 10.0), 3.0, 1e-12);
  EXPECT_NEAR(cast_ray(world, o, kPi / 2, 10.0), 1.5, 1e-12);
  EXPECT_NEAR(cast_ray(world, o, kPi, 10.0), 1.0, 1e-12);
  EXPECT_NEAR(cast_ray(world, o, -kPi / 2, 10.0), 0.5, 1e-12);
  // 45 deg: reaches y = 2 after 1.5 / sin(45 deg), at x = 2.5 < 4.
  EXPECT_NEAR(cast_ray(world, o, kPi / 4, 10.0), 1.5 * std::sqrt(2.0), 1e-12);
  // atan2(1.5, 3) points exactly at the corner (4, 2).
  EXPECT_NEAR(cast_ray(world, o, std::atan2(1.5, 3.0), 10.0), std::hypot(3.0, 1.5), 1e-9);
}

TEST(LidarSimulator, BeyondMaxRangeIsInfinity) {
  const RayWorld world = box_world();
  EXPECT_TRUE(std::isinf(cast_ray(world, {1.0, 0.5}, 0.0, 2.9)));
  EXPECT_NEAR(cast_ray(world, {1.0, 0.5}, 0.0, 3.0), 3.0, 1e-12);
  EXPECT_TRUE(std::isinf(cast_ray(RayWorld{}, {0, 0}, 0.3, 100.0)));
}

TEST(LidarSimulator, RayFromOutsideHitsTheNearFace) {
  EXPECT_NEAR(cast_ray(box_world(), {-1.0, 1.0}, 0.0, 10.0), 1.0, 1e-12);
  EXPECT_TRUE(std::isinf(cast_ray(box_world(), {-1.0, 1.0}, kPi, 10.0)));
}

TEST(LidarSimulator, CastRayAgainstCircle) {
  RayWorld world;
  world.circles.push_back({{2.0, 0.0}, 0.5});
  EXPECT_NEAR(cast_ray(world, {0, 0}, 0.0, 10.0), 1.5, 1e-12);
  EXPECT_TRUE(std::isinf(cast_ray(world, {0, 0}, kPi / 2, 10.0)));
  // Tangent-ish: offset 0.4 < 0.5 hits at x = 2 - sqrt(0.25 - 0.16) = 1.7.
  EXPECT_NEAR(cast_ray(world, {0, 0.4}, 0.0, 10.0), 1.7, 1e-12);
  // From inside: the far side.
  EXPECT_NEAR(cast_ray(world, {2.0, 0.0}, 0.0, 10.0), 0.5, 1e-12);
  // Behind the origin: no hit.
  EXPECT_TRUE(std::isinf(cast_ray(world, {0, 0}, kPi, 10.0)));
}

TEST(LidarSimulator, NearestOfSeveralHits) {
  RayWorld world = box_world();
  world.circles.push_back({{2.0, 0.5}, 0.25});
  EXPECT_NEAR(cast_ray(world, {1.0, 0.5}, 0.0, 10.0), 0.75, 1e-12);
}

TEST(LidarSimulator, ScanUsesMountsAndMarksMisses) {
  LaserSpec front;
  front.mount = Pose2(0.5, 0.0, 0.0);
  front.angle_min_rad = -kPi / 2;
  front.angle_increment_rad = kPi / 2;
  front.beam_count = 3;
  front.range_max_m = 2.0;
  LaserSpec left = front;
  left.mount = Pose2(0.0, 0.25, kPi / 2);
  left.range_max_m = 10.0;
  const LidarLayout layout{"test", {front, left}};

  // Robot at (1, 0.5) facing +y: the front laser sits at (1, 1.0) facing +y.
  const Scan scan = simulate_scan(box_world(), Pose2(1.0, 0.5, kPi / 2), layout, 7.5);
  EXPECT_DOUBLE_EQ(scan.timestamp_s, 7.5);
  ASSERT_EQ(scan.lasers.size(), 2u);
  const Laser& f = scan.lasers[0];
  ASSERT_EQ(f.ranges_m.size(), 3u);
  EXPECT_FLOAT_EQ(f.ranges_m[0], 2.0f);  // to the right (+x): 3 m > range_max: no return
  EXPECT_FALSE(f.is_return(0));
  EXPECT_FLOAT_EQ(f.ranges_m[1], 1.0f);  // ahead (+y) from y = 1
  EXPECT_TRUE(f.is_return(1));
  EXPECT_FLOAT_EQ(f.ranges_m[2], 1.0f);  // left (-x) from x = 1
  EXPECT_DOUBLE_EQ(f.mount.x, 0.5);
  // The left laser sits at (0.75, 0.5) facing -x; its beams: +y, -x, -y.
  const Laser& l = scan.lasers[1];
  EXPECT_FLOAT_EQ(l.ranges_m[0], 1.5f);
  EXPECT_FLOAT_EQ(l.ranges_m[1], 0.75f);
  EXPECT_FLOAT_EQ(l.ranges_m[2], 0.5f);
}

TEST(LidarSimulator, HitsCloserThanRangeMinAreNoReturn) {
  LaserSpec spec;
  spec.angle_min_rad = 0.0;
  spec.angle_increment_rad = 0.1;
  spec.beam_count = 1;
  spec.range_min_m = 0.6;
  spec.range_max_m = 5.0;
  const Scan scan = simulate_scan(box_world(), Pose2(3.5, 1.0, 0.0), {"t", {spec}});
  EXPECT_FALSE(scan.lasers[0].is_return(0));
  EXPECT_FLOAT_EQ(scan.lasers[0].ranges_m[0], 5.0f);
}

}  // namespace
}  // namespace psoloc
