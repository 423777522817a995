#include "ros/bridge/laser_from_scan.h"

#include <gtest/gtest.h>

namespace psoloc::bridge {
namespace {

TEST(LaserFromScan, CopiesACounterClockwiseScan) {
  LaserScanFields f;
  f.angle_min_rad = -1.0;
  f.angle_increment_rad = 0.5;
  f.range_min_m = 0.1;
  f.range_max_m = 8.0;
  f.ranges_m = {1.0f, 2.0f, 3.0f};
  const client::Laser laser = laser_from_scan(f, {0.2, 0.0, 0.1});
  EXPECT_EQ(laser.angle_min_rad, -1.0);
  EXPECT_EQ(laser.angle_increment_rad, 0.5);
  EXPECT_EQ(laser.range_min_m, 0.1);
  EXPECT_EQ(laser.range_max_m, 8.0);
  EXPECT_EQ(laser.ranges_m, f.ranges_m);
  EXPECT_EQ(laser.mount.x, 0.2);
}

TEST(LaserFromScan, AClockwiseScanIsTheSameBeamsListedFromTheOtherEnd) {
  LaserScanFields f;
  f.angle_min_rad = 1.0;  // beams at 1.0, 0.5, 0.0
  f.angle_increment_rad = -0.5;
  f.ranges_m = {1.0f, 2.0f, 3.0f};
  const client::Laser laser = laser_from_scan(f, {});
  EXPECT_DOUBLE_EQ(laser.angle_min_rad, 0.0);
  EXPECT_DOUBLE_EQ(laser.angle_increment_rad, 0.5);
  EXPECT_EQ(laser.ranges_m, (std::vector<float>{3.0f, 2.0f, 1.0f}));  // 3 m at 0.0 rad
}

}  // namespace
}  // namespace psoloc::bridge
