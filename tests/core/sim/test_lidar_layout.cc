#include "core/sim/lidar_layout.h"

#include <gtest/gtest.h>

namespace psoloc {
namespace {

TEST(LidarLayout, PepperHasThreeNarrowLasers) {
  const LidarLayout layout = pepper_lidar_layout();
  ASSERT_TRUE(validate(layout).ok());
  ASSERT_EQ(layout.lasers.size(), 3u);
  const double yaws[3] = {0.0, kPi / 2, -kPi / 2};
  for (size_t i = 0; i < 3; ++i) {
    const LaserSpec& l = layout.lasers[i];
    EXPECT_EQ(l.beam_count, 15);
    EXPECT_NEAR(l.angle_min_rad, deg_to_rad(-28.0), 1e-12);
    EXPECT_NEAR(l.angle_min_rad + 14 * l.angle_increment_rad, deg_to_rad(28.0), 1e-12);
    EXPECT_DOUBLE_EQ(l.range_max_m, 5.0);
    EXPECT_NEAR(l.mount.theta, yaws[i], 1e-12);
  }
  EXPECT_GT(layout.lasers[0].mount.x, 0.0);
  EXPECT_GT(layout.lasers[1].mount.y, 0.0);
  EXPECT_LT(layout.lasers[2].mount.y, 0.0);
}

TEST(LidarLayout, OtherLayouts) {
  const LidarLayout single = single270_lidar_layout();
  ASSERT_TRUE(validate(single).ok());
  ASSERT_EQ(single.lasers.size(), 1u);
  EXPECT_EQ(single.lasers[0].beam_count, 271);
  EXPECT_NEAR(single.lasers[0].angle_min_rad + 270 * single.lasers[0].angle_increment_rad,
              deg_to_rad(135.0), 1e-12);
  const LidarLayout flaser = flaser180_lidar_layout();
  ASSERT_TRUE(validate(flaser).ok());
  EXPECT_EQ(flaser.lasers[0].beam_count, 180);
  EXPECT_DOUBLE_EQ(flaser.lasers[0].angle_min_rad, -kPi / 2);
}

TEST(LidarLayout, ByName) {
  for (const char* name : {"pepper", "single270", "flaser180"}) {
    const Result<LidarLayout> layout = lidar_layout_by_name(name);
    ASSERT_TRUE(layout.ok()) << name;
    EXPECT_EQ(layout->name, name);
  }
  const Result<LidarLayout> bad = lidar_layout_by_name("velodyne");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().find("velodyne"), std::string::npos);
}

TEST(LidarLayout, MakeLaserStartsAsNoReturn) {
  const Laser laser = make_laser(pepper_lidar_layout().lasers[1]);
  ASSERT_EQ(laser.ranges_m.size(), 15u);
  for (size_t i = 0; i < laser.ranges_m.size(); ++i) EXPECT_FALSE(laser.is_return(i));
  EXPECT_NEAR(laser.mount.theta, kPi / 2, 1e-12);
}

TEST(LidarLayout, ValidateNamesTheField) {
  LidarLayout layout = pepper_lidar_layout();
  layout.lasers[2].angle_increment_rad = 0.0;
  Status s = validate(layout);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().find("lasers[2].angle_increment_rad"), std::string::npos) << s.error();
  layout = pepper_lidar_layout();
  layout.lasers[0].beam_count = 0;
  s = validate(layout);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().find("lasers[0].beam_count"), std::string::npos) << s.error();
  layout.lasers.clear();
  EXPECT_FALSE(validate(layout).ok());
}

}  // namespace
}  // namespace psoloc
