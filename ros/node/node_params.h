#pragma once

// The node's ROS parameters (private namespace, ~name). Names follow AMCL's where
// the meaning is the same (base_frame_id, odom_frame_id, global_frame_id,
// tf_broadcast, transform_tolerance); the rest say what psoloc adds. README "Use
// with ROS" lists them with their defaults: these.

#include <ros/node_handle.h>

#include <string>
#include <vector>

#include "ros/bridge/estimate_publication.h"
#include "ros/node/psoloc_link.h"

namespace psoloc::ros_node {

enum class OdometrySource { kTf, kTopic };

struct NodeParams {
  LinkSettings link;  // server, token_file, tls_ca, map_name, map_file, preset, config_file, seed
  std::vector<std::string> scan_topics{"scan"};  // one per laser
  std::string base_frame_id = "base_footprint";
  std::string odom_frame_id = "odom";
  std::string global_frame_id = "map";
  bool tf_broadcast = true;
  double transform_tolerance_s = 0.1;                    // map->odom is stamped this far ahead
  OdometrySource odometry_source = OdometrySource::kTf;  // ~odometry_source: "tf" | "topic"
  std::string odom_topic = "odom";                       // with odometry_source "topic"
  double scan_sync_tolerance_s = 0.02;                   // lasers of one scan: stamps this close
  double odom_wait_s = 0.5;  // a scan waits this long for its odometry and mount TF
  bridge::FallbackCovariance fallback_covariance;  // ~fallback_covariance_xy / _yaw
};

// Reads ~params over the defaults above. Returns an error message naming the
// parameter, or empty.
std::string read_params(const ros::NodeHandle& private_nh, NodeParams* params);

}  // namespace psoloc::ros_node
