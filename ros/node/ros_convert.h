#pragma once

// ROS 1 messages <-> the SDK's plain types. 2D only: z, roll and pitch are dropped
// on the way in and zero on the way out.

#include <geometry_msgs/Pose.h>
#include <geometry_msgs/Transform.h>
#include <ros/time.h>
#include <sensor_msgs/LaserScan.h>

#include "psoloc/client/types.h"
#include "ros/bridge/laser_from_scan.h"

namespace psoloc::ros_node {

client::Pose2 to_pose2(const geometry_msgs::Pose& pose);
client::Pose2 to_pose2(const geometry_msgs::Transform& transform);
geometry_msgs::Pose to_pose_msg(const client::Pose2& pose);
geometry_msgs::Transform to_transform_msg(const client::Pose2& pose);

bridge::LaserScanFields to_fields(const sensor_msgs::LaserScan& scan);

// Seconds <-> ros::Time; a stamp psoloc echoes goes back to the same ros::Time.
inline double to_seconds(const ros::Time& time) { return time.toSec(); }
ros::Time to_ros_time(double seconds);

}  // namespace psoloc::ros_node
