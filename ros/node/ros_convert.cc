#include "ros/node/ros_convert.h"

#include <cmath>

namespace psoloc::ros_node {

namespace {

// Yaw of a unit quaternion (rotation about z), as tf2::getYaw computes it.
double yaw(const geometry_msgs::Quaternion& q) {
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}

geometry_msgs::Quaternion yaw_quaternion(double theta) {
  geometry_msgs::Quaternion q;
  q.z = std::sin(theta / 2.0);
  q.w = std::cos(theta / 2.0);
  return q;
}

}  // namespace

client::Pose2 to_pose2(const geometry_msgs::Pose& pose) {
  return {pose.position.x, pose.position.y, yaw(pose.orientation)};
}

client::Pose2 to_pose2(const geometry_msgs::Transform& transform) {
  return {transform.translation.x, transform.translation.y, yaw(transform.rotation)};
}

geometry_msgs::Pose to_pose_msg(const client::Pose2& pose) {
  geometry_msgs::Pose out;
  out.position.x = pose.x;
  out.position.y = pose.y;
  out.orientation = yaw_quaternion(pose.theta);
  return out;
}

geometry_msgs::Transform to_transform_msg(const client::Pose2& pose) {
  geometry_msgs::Transform out;
  out.translation.x = pose.x;
  out.translation.y = pose.y;
  out.rotation = yaw_quaternion(pose.theta);
  return out;
}

bridge::LaserScanFields to_fields(const sensor_msgs::LaserScan& scan) {
  bridge::LaserScanFields fields;
  fields.angle_min_rad = scan.angle_min;
  fields.angle_increment_rad = scan.angle_increment;
  fields.range_min_m = scan.range_min;
  fields.range_max_m = scan.range_max;
  fields.ranges_m = scan.ranges;
  return fields;
}

ros::Time to_ros_time(double seconds) {
  ros::Time time;
  time.fromSec(seconds);
  return time;
}

}  // namespace psoloc::ros_node
