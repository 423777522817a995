// psoloc_ros_node: psoloc as a ROS 1 localizer (AMCL's interface); see bridge_node.h.
#include <ros/ros.h>

#include "ros/node/bridge_node.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "psoloc_ros_node");
  ros::NodeHandle nh;
  ros::NodeHandle private_nh("~");
  psoloc::ros_node::BridgeNode node;
  if (!node.start(nh, private_nh)) return 1;
  ros::spin();
  node.shutdown();
  return 0;
}
