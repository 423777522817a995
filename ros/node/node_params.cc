#include "ros/node/node_params.h"

#include <sstream>

namespace psoloc::ros_node {

namespace {

// ~scan_topics: a list ["front", "rear"] or one string "front rear".
std::string read_scan_topics(const ros::NodeHandle& nh, std::vector<std::string>* topics) {
  XmlRpc::XmlRpcValue value;
  if (!nh.getParam("scan_topics", value)) return "";
  std::vector<std::string> out;
  if (value.getType() == XmlRpc::XmlRpcValue::TypeString) {
    std::istringstream words(static_cast<std::string>(value));
    for (std::string word; words >> word;) out.push_back(word);
  } else if (value.getType() == XmlRpc::XmlRpcValue::TypeArray) {
    for (int i = 0; i < value.size(); ++i) {
      if (value[i].getType() != XmlRpc::XmlRpcValue::TypeString) {
        return "~scan_topics[" + std::to_string(i) + "] is not a string";
      }
      out.push_back(static_cast<std::string>(value[i]));
    }
  } else {
    return "~scan_topics must be a list of topic names or one space-separated string";
  }
  if (out.empty()) return "~scan_topics is empty: name at least one LaserScan topic";
  *topics = out;
  return "";
}

}  // namespace

std::string read_params(const ros::NodeHandle& nh, NodeParams* p) {
  LinkSettings& link = p->link;
  nh.param<std::string>("server", link.server, "127.0.0.1:50051");
  nh.param<std::string>("token_file", link.token_file, "");
  nh.param<std::string>("tls_ca", link.tls_ca, "");
  nh.param<std::string>("map_name", link.map_name, "map");
  nh.param<std::string>("map_file", link.map_file, "");
  nh.param<std::string>("preset", link.preset, "default");
  nh.param<std::string>("config_file", link.config_file, "");
  int seed = -1;
  nh.param("seed", seed, -1);  // ROS params are 32-bit ints; < 0 keeps the preset's seed
  if (seed >= 0) link.seed = static_cast<uint64_t>(seed);

  if (std::string error = read_scan_topics(nh, &p->scan_topics); !error.empty()) return error;
  nh.param<std::string>("base_frame_id", p->base_frame_id, p->base_frame_id);
  nh.param<std::string>("odom_frame_id", p->odom_frame_id, p->odom_frame_id);
  nh.param<std::string>("global_frame_id", p->global_frame_id, p->global_frame_id);
  nh.param("tf_broadcast", p->tf_broadcast, p->tf_broadcast);
  nh.param("transform_tolerance", p->transform_tolerance_s, p->transform_tolerance_s);
  std::string source;
  nh.param<std::string>("odometry_source", source, "tf");
  if (source == "tf") {
    p->odometry_source = OdometrySource::kTf;
  } else if (source == "topic") {
    p->odometry_source = OdometrySource::kTopic;
  } else {
    return "~odometry_source is '" + source + "', expected 'tf' or 'topic'";
  }
  nh.param<std::string>("odom_topic", p->odom_topic, p->odom_topic);
  nh.param("scan_sync_tolerance", p->scan_sync_tolerance_s, p->scan_sync_tolerance_s);
  nh.param("odom_wait", p->odom_wait_s, p->odom_wait_s);
  nh.param("fallback_covariance_xy", p->fallback_covariance.xy_variance_m2,
           p->fallback_covariance.xy_variance_m2);
  nh.param("fallback_covariance_yaw", p->fallback_covariance.yaw_variance_rad2,
           p->fallback_covariance.yaw_variance_rad2);

  if (!(p->transform_tolerance_s >= 0.0)) return "~transform_tolerance must be >= 0 (s)";
  if (!(p->scan_sync_tolerance_s >= 0.0)) return "~scan_sync_tolerance must be >= 0 (s)";
  if (!(p->odom_wait_s >= 0.0)) return "~odom_wait must be >= 0 (s)";
  if (!(p->fallback_covariance.xy_variance_m2 >= 0.0))
    return "~fallback_covariance_xy must be >= 0";
  if (!(p->fallback_covariance.yaw_variance_rad2 >= 0.0)) {
    return "~fallback_covariance_yaw must be >= 0";
  }
  return "";
}

}  // namespace psoloc::ros_node
