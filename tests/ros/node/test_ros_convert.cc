#include "ros/node/ros_convert.h"

#include <gtest/gtest.h>

#include <cmath>

namespace psoloc::ros_node {
namespace {

TEST(RosConvert, PoseRoundTripsThroughAYawQuaternion) {
  for (const double theta : {0.0, 0.3, -2.9, M_PI, -M_PI / 2}) {
    const client::Pose2 pose{1.5, -2.25, theta};
    const geometry_msgs::Pose msg = to_pose_msg(pose);
    EXPECT_DOUBLE_EQ(msg.position.z, 0.0);
    EXPECT_NEAR(std::hypot(msg.orientation.z, msg.orientation.w), 1.0, 1e-15);
    const client::Pose2 back = to_pose2(msg);
    EXPECT_DOUBLE_EQ(back.x, 1.5);
    EXPECT_DOUBLE_EQ(back.y, -2.25);
    EXPECT_NEAR(std::remainder(back.theta - theta, 2 * M_PI), 0.0, 1e-12) << theta;
    const client::Pose2 via_transform = to_pose2(to_transform_msg(pose));
    EXPECT_NEAR(std::remainder(via_transform.theta - theta, 2 * M_PI), 0.0, 1e-12);
  }
}

TEST(RosConvert, YawIgnoresRollAndPitchOfAFlatMountedSensor) {
  // A laser mounted upright at 90 deg yaw and 1 m up: psoloc sees (x, y, yaw).
  geometry_msgs::Transform t;
  t.translation.x = 0.2;
  t.translation.z = 1.0;
  t.rotation.z = std::sin(M_PI / 4);
  t.rotation.w = std::cos(M_PI / 4);
  const client::Pose2 mount = to_pose2(t);
  EXPECT_DOUBLE_EQ(mount.x, 0.2);
  EXPECT_NEAR(mount.theta, M_PI / 2, 1e-12);
}

TEST(RosConvert, LaserScanFieldsAndStamps) {
  sensor_msgs::LaserScan scan;
  scan.angle_min = -1.0f;
  scan.angle_increment = 0.25f;
  scan.range_min = 0.1f;
  scan.range_max = 6.0f;
  scan.ranges = {1.0f, std::nanf(""), 2.5f};
  const bridge::LaserScanFields f = to_fields(scan);
  EXPECT_EQ(f.angle_min_rad, -1.0);
  EXPECT_EQ(f.angle_increment_rad, 0.25);
  EXPECT_FLOAT_EQ(static_cast<float>(f.range_min_m), 0.1f);
  EXPECT_EQ(f.range_max_m, 6.0);
  ASSERT_EQ(f.ranges_m.size(), 3u);
  EXPECT_TRUE(std::isnan(f.ranges_m[1]));
  const ros::Time stamp(1798039100, 85073109);
  EXPECT_EQ(to_ros_time(to_seconds(stamp)).sec, stamp.sec);
  EXPECT_NEAR(static_cast<double>(to_ros_time(to_seconds(stamp)).nsec), stamp.nsec, 1000.0);
}

}  // namespace
}  // namespace psoloc::ros_node
