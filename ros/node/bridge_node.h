#pragma once

// BridgeNode: psoloc as a ROS 1 localizer in AMCL's place. It converts messages and
// calls the bridge core (ros/bridge) and the server link (psoloc_link.h); the logic
// lives in those. Topics, relative to the node's namespace:
//   in:  <scan_topics> (sensor_msgs/LaserScan, one per laser), odometry from TF
//        odom->base or <odom_topic> (nav_msgs/Odometry), initialpose (a pose hint
//        the server verifies: Session::set_pose_hint)
//   out: amcl_pose (verified poses only), particlecloud (the hypotheses),
//        psoloc/status (diagnostic_msgs/DiagnosticStatus), TF map->odom
//   service: global_localization (std_srvs/Empty: Session::relocalize)
// Threads: ROS callbacks on the spinner, estimates on the SDK's reader thread; one
// mutex guards the bridge state, and no SDK call that joins SDK threads runs under it.

#include <diagnostic_msgs/DiagnosticStatus.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>
#include <std_srvs/Empty.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_broadcaster.h>
#include <tf2_ros/transform_listener.h>

#include <chrono>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "psoloc/client/map_odom_correction.h"
#include "ros/bridge/estimate_publication.h"
#include "ros/bridge/odometry_buffer.h"
#include "ros/bridge/odometry_tracker.h"
#include "ros/bridge/scan_assembler.h"
#include "ros/node/node_params.h"
#include "ros/node/psoloc_link.h"

namespace psoloc::ros_node {

class BridgeNode {
 public:
  // Connects and opens the first session; false (and logged) when the parameters
  // or files are bad. A server that is down is not an error: the node retries.
  bool start(ros::NodeHandle& nh, ros::NodeHandle& private_nh);
  void shutdown();

 private:
  using Clock = std::chrono::steady_clock;
  struct PendingScan {
    bridge::AssembledScan assembled;
    Clock::time_point received;  // when the message completing it arrived
  };

  void on_scan(size_t laser_index, const sensor_msgs::LaserScan::ConstPtr& message);
  void on_odometry(const nav_msgs::Odometry::ConstPtr& message);
  void on_initial_pose(const geometry_msgs::PoseWithCovarianceStamped::ConstPtr& message);
  bool on_global_localization(std_srvs::Empty::Request&, std_srvs::Empty::Response&);
  void on_estimate(const client::PoseEstimate& estimate);
  void on_session_state(client::SessionState state, const std::string& why);
  void on_watchdog(const ros::WallTimerEvent&);
  void on_retry(const ros::WallTimerEvent&);

  // Sends every pending scan whose odometry is known; drops those that waited too long.
  void send_ready_scans_locked();
  std::optional<client::Pose2> odometry_at_locked(double stamp_s, bool* never);
  void broadcast_map_odom_locked(double stamp_s);
  void publish_status_locked(const bridge::EstimatePublication* publication);
  void open_session();  // not under mutex_
  // ROS time went backwards (a bag restarted, a simulator reset): true once per jump.
  bool time_jumped_back();

  NodeParams params_;
  std::unique_ptr<PsolocLink> link_;
  std::vector<ros::Subscriber> scan_subscribers_;
  ros::Subscriber odom_subscriber_;
  ros::Subscriber initial_pose_subscriber_;
  ros::Publisher pose_publisher_;
  ros::Publisher cloud_publisher_;
  ros::Publisher status_publisher_;
  ros::ServiceServer global_localization_service_;
  ros::WallTimer watchdog_;
  ros::WallTimer retry_;  // re-checks scans waiting for TF odometry
  std::unique_ptr<tf2_ros::Buffer> tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  std::unique_ptr<tf2_ros::TransformBroadcaster> tf_broadcaster_;

  std::mutex mutex_;  // guards everything below
  std::unique_ptr<bridge::ScanAssembler> assembler_;
  bridge::OdometryBuffer odometry_{2.0};
  bridge::OdometryTracker tracker_;
  client::MapOdomCorrection correction_;
  std::deque<PendingScan> pending_;
  std::map<uint64_t, Clock::time_point> in_flight_;  // sequence -> scan received
  std::optional<double> latest_scan_stamp_s_;
  ros::Time last_broadcast_;  // map->odom stamps must increase (tf2 drops repeats)
  ros::Time last_now_;        // ros::Time::now() at the last scan message
  std::string session_state_ = "CONNECTING";
  std::string session_why_;
  bool restart_session_ = false;
  uint64_t bad_messages_ = 0;
};

}  // namespace psoloc::ros_node
