#include "ros/node/bridge_node.h"

#include <geometry_msgs/PoseArray.h>
#include <geometry_msgs/TransformStamped.h>

#include <algorithm>
#include <utility>

#include "ros/node/ros_convert.h"

namespace psoloc::ros_node {

namespace {

// In-flight scans remembered for the latency figure; older ones were coalesced.
constexpr size_t kMaxInFlight = 1024;

std::string state_name(client::SessionState state) { return std::string(client::to_string(state)); }

}  // namespace

bool BridgeNode::start(ros::NodeHandle& nh, ros::NodeHandle& private_nh) {
  if (std::string error = read_params(private_nh, &params_); !error.empty()) {
    ROS_FATAL("psoloc_ros_node: %s", error.c_str());
    return false;
  }
  LinkCallbacks callbacks;
  callbacks.on_estimate = [this](const client::PoseEstimate& e) { on_estimate(e); };
  callbacks.on_state = [this](client::SessionState s, const std::string& why) {
    on_session_state(s, why);
  };
  client::StatusOr<std::unique_ptr<PsolocLink>> link =
      PsolocLink::create(params_.link, std::move(callbacks));
  if (!link.ok()) {
    ROS_FATAL("psoloc_ros_node: %s", link.status().to_string().c_str());
    return false;
  }
  link_ = std::move(*link);
  assembler_ = std::make_unique<bridge::ScanAssembler>(params_.scan_topics.size(),
                                                       params_.scan_sync_tolerance_s);
  tf_buffer_ = std::make_unique<tf2_ros::Buffer>();
  tf_listener_ = std::make_unique<tf2_ros::TransformListener>(*tf_buffer_);
  tf_broadcaster_ = std::make_unique<tf2_ros::TransformBroadcaster>();

  // Latched, as AMCL's: a late subscriber gets the last verified pose at once. Queues
  // hold a burst of estimates (re-sent scans after a reconnect) for a slow subscriber.
  pose_publisher_ = nh.advertise<geometry_msgs::PoseWithCovarianceStamped>("amcl_pose", 16, true);
  cloud_publisher_ = nh.advertise<geometry_msgs::PoseArray>("particlecloud", 16, true);
  status_publisher_ = nh.advertise<diagnostic_msgs::DiagnosticStatus>("psoloc/status", 64, true);

  for (size_t i = 0; i < params_.scan_topics.size(); ++i) {
    const boost::function<void(const sensor_msgs::LaserScan::ConstPtr&)> callback =
        [this, i](const sensor_msgs::LaserScan::ConstPtr& m) { on_scan(i, m); };
    scan_subscribers_.push_back(
        nh.subscribe<sensor_msgs::LaserScan>(params_.scan_topics[i], 10, callback));
  }
  if (params_.odometry_source == OdometrySource::kTopic) {
    const boost::function<void(const nav_msgs::Odometry::ConstPtr&)> callback =
        [this](const nav_msgs::Odometry::ConstPtr& m) { on_odometry(m); };
    odom_subscriber_ = nh.subscribe<nav_msgs::Odometry>(params_.odom_topic, 100, callback);
  }
  const boost::function<void(const geometry_msgs::PoseWithCovarianceStamped::ConstPtr&)>
      initial_pose = [this](const geometry_msgs::PoseWithCovarianceStamped::ConstPtr& m) {
        on_initial_pose(m);
      };
  initial_pose_subscriber_ =
      nh.subscribe<geometry_msgs::PoseWithCovarianceStamped>("initialpose", 2, initial_pose);
  global_localization_service_ =
      nh.advertiseService("global_localization", &BridgeNode::on_global_localization, this);
  watchdog_ = nh.createWallTimer(ros::WallDuration(1.0), &BridgeNode::on_watchdog, this);
  // Scans waiting for TF odometry are re-checked at this period (stopped when none wait).
  retry_ = nh.createWallTimer(ros::WallDuration(0.005), &BridgeNode::on_retry, this, false, false);

  ROS_INFO("psoloc_ros_node: server %s, map '%s', %zu scan topic(s), odometry from %s",
           link_->server().c_str(), params_.link.map_name.c_str(), params_.scan_topics.size(),
           params_.odometry_source == OdometrySource::kTf ? "TF" : params_.odom_topic.c_str());
  open_session();
  return true;
}

void BridgeNode::shutdown() {
  watchdog_.stop();
  retry_.stop();
  if (link_) link_->close_session();
  link_.reset();
}

void BridgeNode::open_session() {
  const client::Status started = link_->start_session();
  std::lock_guard<std::mutex> lock(mutex_);
  if (!started.ok()) {
    restart_session_ = true;
    session_state_ = "NO_SESSION";
    session_why_ = started.to_string();
    ROS_WARN_THROTTLE(10.0, "psoloc_ros_node: no session on %s (retrying every second): %s",
                      link_->server().c_str(), session_why_.c_str());
    return;
  }
  restart_session_ = false;
  // A new session: the first scan's delta is identity, old sequences are void. The
  // last map->odom is kept (and keeps aging) until the new session verifies a pose.
  tracker_.reset();
  in_flight_.clear();
  ROS_INFO("psoloc_ros_node: session %s", link_->session_id().c_str());
}

bool BridgeNode::time_jumped_back() {
  const ros::Time now = ros::Time::now();
  std::lock_guard<std::mutex> lock(mutex_);
  const bool jumped = now < last_now_;
  const double back_s = (last_now_ - now).toSec();
  last_now_ = now;
  if (!jumped) return false;
  // Everything stamped in the old timeline is void: the scan being assembled, the
  // odometry, the held correction (its odom frame may not be the new one's).
  ROS_WARN("psoloc_ros_node: ROS time jumped back (%.3f s); starting over with a new session",
           back_s);
  assembler_ = std::make_unique<bridge::ScanAssembler>(params_.scan_topics.size(),
                                                       params_.scan_sync_tolerance_s);
  odometry_.clear();
  pending_.clear();
  correction_.forget();
  latest_scan_stamp_s_.reset();
  last_broadcast_ = ros::Time();
  return true;
}

void BridgeNode::on_scan(size_t laser_index, const sensor_msgs::LaserScan::ConstPtr& message) {
  if (time_jumped_back()) open_session();
  client::Pose2 mount;
  try {
    // Mounts are static in practice: the latest TF. The first scans can arrive before
    // the TF listener (its own thread) has the static transforms, as when a bag starts:
    // they wait up to odom_wait for it instead of being skipped.
    const geometry_msgs::TransformStamped base_from_laser =
        tf_buffer_->lookupTransform(params_.base_frame_id, message->header.frame_id, ros::Time(0),
                                    ros::Duration(params_.odom_wait_s));
    mount = to_pose2(base_from_laser.transform);
  } catch (const tf2::TransformException& error) {
    std::lock_guard<std::mutex> lock(mutex_);
    ++bad_messages_;
    ROS_WARN_THROTTLE(5.0, "psoloc_ros_node: %s: no TF %s -> %s, scan skipped: %s",
                      params_.scan_topics[laser_index].c_str(), params_.base_frame_id.c_str(),
                      message->header.frame_id.c_str(), error.what());
    return;
  }
  bridge::LaserReading reading;
  reading.laser_index = laser_index;
  reading.stamp_s = to_seconds(message->header.stamp);
  reading.laser = bridge::laser_from_scan(to_fields(*message), mount);

  std::lock_guard<std::mutex> lock(mutex_);
  const std::vector<bridge::AssembledScan> scans = assembler_->add(std::move(reading));
  if (scans.empty()) return;
  for (const bridge::AssembledScan& scan : scans) {
    pending_.push_back({scan, Clock::now()});
    latest_scan_stamp_s_ = scan.scan.timestamp_s;
  }
  send_ready_scans_locked();
  // As AMCL: every scan re-publishes the held correction, stamped ahead.
  broadcast_map_odom_locked(*latest_scan_stamp_s_);
}

void BridgeNode::on_odometry(const nav_msgs::Odometry::ConstPtr& message) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!odometry_.add(to_seconds(message->header.stamp), to_pose2(message->pose.pose))) {
    ++bad_messages_;
    ROS_WARN_THROTTLE(5.0, "psoloc_ros_node: %s: odometry out of order or not finite, skipped",
                      params_.odom_topic.c_str());
    return;
  }
  send_ready_scans_locked();
}

void BridgeNode::on_retry(const ros::WallTimerEvent&) {
  std::lock_guard<std::mutex> lock(mutex_);
  send_ready_scans_locked();
}

std::optional<client::Pose2> BridgeNode::odometry_at_locked(double stamp_s, bool* never) {
  *never = false;
  if (params_.odometry_source == OdometrySource::kTopic) {
    const bridge::OdometryAt at = odometry_.at(stamp_s);
    if (at.result == bridge::OdometryLookup::kReady) return at.pose;
    *never = at.result == bridge::OdometryLookup::kTooOld;
    return std::nullopt;
  }
  const ros::Time stamp = to_ros_time(stamp_s);
  if (!tf_buffer_->canTransform(params_.odom_frame_id, params_.base_frame_id, stamp)) {
    return std::nullopt;
  }
  try {
    return to_pose2(
        tf_buffer_->lookupTransform(params_.odom_frame_id, params_.base_frame_id, stamp).transform);
  } catch (const tf2::TransformException&) {
    return std::nullopt;
  }
}

void BridgeNode::send_ready_scans_locked() {
  while (!pending_.empty()) {
    PendingScan& front = pending_.front();
    bool never = false;
    const std::optional<client::Pose2> odom =
        odometry_at_locked(front.assembled.scan.timestamp_s, &never);
    if (!odom) {
      const double waited_s = std::chrono::duration<double>(Clock::now() - front.received).count();
      if (!never && waited_s < params_.odom_wait_s) {
        if (params_.odometry_source == OdometrySource::kTf) retry_.start();
        return;  // its odometry may still come; later scans wait behind it
      }
      ++bad_messages_;
      ROS_WARN_THROTTLE(5.0, "psoloc_ros_node: no odometry %s -> %s at scan stamp %.6f, skipped",
                        params_.odom_frame_id.c_str(), params_.base_frame_id.c_str(),
                        front.assembled.scan.timestamp_s);
      pending_.pop_front();
      continue;
    }
    if (front.assembled.missing_lasers > 0) {
      ROS_WARN_THROTTLE(5.0, "psoloc_ros_node: scan at %.6f has %zu of %zu lasers",
                        front.assembled.scan.timestamp_s, front.assembled.scan.lasers.size(),
                        assembler_->laser_count());
    }
    const client::StatusOr<uint64_t> sent =
        link_->send(front.assembled.scan, tracker_.delta_to(*odom));
    if (sent.ok()) {
      tracker_.commit(*odom);
      correction_.remember(*sent, *odom);
      in_flight_[*sent] = front.received;
      while (in_flight_.size() > kMaxInFlight) in_flight_.erase(in_flight_.begin());
    } else if (sent.status().code == client::StatusCode::kInvalidArgument) {
      // A malformed message: skipped; its motion goes with the next scan.
      ++bad_messages_;
      ROS_WARN("psoloc_ros_node: scan at %.6f refused (lasers in scan_topics order): %s",
               front.assembled.scan.timestamp_s, sent.status().to_string().c_str());
    } else {
      ROS_WARN_THROTTLE(5.0, "psoloc_ros_node: scan not sent: %s",
                        sent.status().to_string().c_str());
    }
    pending_.pop_front();
  }
  retry_.stop();
}

void BridgeNode::on_estimate(const client::PoseEstimate& estimate) {
  std::lock_guard<std::mutex> lock(mutex_);
  double latency_ms = 0.0;
  if (const auto it = in_flight_.find(estimate.sequence); it != in_flight_.end()) {
    latency_ms = std::chrono::duration<double, std::milli>(Clock::now() - it->second).count();
  }
  in_flight_.erase(in_flight_.begin(), in_flight_.upper_bound(estimate.sequence));
  const bridge::EstimatePublication publication =
      bridge::plan_publication(estimate, params_.fallback_covariance, latency_ms);
  const bool corrected = correction_.on_estimate(estimate);
  const ros::Time stamp = to_ros_time(estimate.timestamp_s);
  if (publication.publish_pose) {
    geometry_msgs::PoseWithCovarianceStamped pose;
    pose.header.stamp = stamp;
    pose.header.frame_id = params_.global_frame_id;
    pose.pose.pose = to_pose_msg(publication.pose);
    std::copy(publication.covariance.begin(), publication.covariance.end(),
              pose.pose.covariance.begin());
    pose_publisher_.publish(pose);
  }
  geometry_msgs::PoseArray cloud;
  cloud.header.stamp = stamp;
  cloud.header.frame_id = params_.global_frame_id;
  for (const client::Pose2& p : publication.cloud) cloud.poses.push_back(to_pose_msg(p));
  cloud_publisher_.publish(cloud);
  if (corrected)
    broadcast_map_odom_locked(std::max(estimate.timestamp_s, latest_scan_stamp_s_.value_or(0.0)));
  publish_status_locked(&publication);
}

void BridgeNode::broadcast_map_odom_locked(double stamp_s) {
  const std::optional<client::Correction>& correction = correction_.current();
  if (!params_.tf_broadcast || !correction) return;
  ros::Time stamp = to_ros_time(stamp_s + params_.transform_tolerance_s);
  // tf2 keeps the first transform of a stamp: a new correction needs a newer one.
  if (stamp <= last_broadcast_) stamp = last_broadcast_ + ros::Duration(0, 1);
  last_broadcast_ = stamp;
  geometry_msgs::TransformStamped transform;
  transform.header.stamp = stamp;
  transform.header.frame_id = params_.global_frame_id;
  transform.child_frame_id = params_.odom_frame_id;
  transform.transform = to_transform_msg(correction->map_from_odom);
  tf_broadcaster_->sendTransform(transform);
}

void BridgeNode::publish_status_locked(const bridge::EstimatePublication* publication) {
  diagnostic_msgs::DiagnosticStatus status;
  status.name = "psoloc";
  status.hardware_id = link_ ? link_->session_id() : "";
  if (publication != nullptr) {
    status.level = static_cast<uint8_t>(publication->level);
    status.message = publication->message;
    for (const auto& [key, value] : publication->values) {
      diagnostic_msgs::KeyValue kv;
      kv.key = key;
      kv.value = value;
      status.values.push_back(kv);
    }
  } else {
    // The periodic status between estimates: the connection and the held correction.
    const bool connected = session_state_ == "CONNECTED";
    status.level = static_cast<uint8_t>(connected ? bridge::DiagnosticLevel::kOk
                                                  : bridge::DiagnosticLevel::kStale);
    status.message = "session " + session_state_;
  }
  auto add = [&status](const std::string& key, const std::string& value) {
    diagnostic_msgs::KeyValue kv;
    kv.key = key;
    kv.value = value;
    status.values.push_back(kv);
  };
  add("session_state", session_state_);
  if (!session_why_.empty()) add("session_error", session_why_);
  const std::optional<client::Correction>& correction = correction_.current();
  if (correction && latest_scan_stamp_s_) {
    add("map_odom_age_s", std::to_string(*latest_scan_stamp_s_ - correction->verified_stamp_s));
  } else {
    add("map_odom_age_s", "none");
  }
  add("bad_messages", std::to_string(bad_messages_));
  add("partial_scans", std::to_string(assembler_->stats().partial));
  add("stale_laser_messages", std::to_string(assembler_->stats().stale));
  status_publisher_.publish(status);
}

void BridgeNode::on_session_state(client::SessionState state, const std::string& why) {
  std::lock_guard<std::mutex> lock(mutex_);
  session_state_ = state_name(state);
  session_why_ = why;
  if (state == client::SessionState::kFailed) {
    // Typically a restarted server that forgot the session: the watchdog opens a new one.
    restart_session_ = true;
    ROS_WARN("psoloc_ros_node: session failed (%s); opening a new one", why.c_str());
  } else if (state == client::SessionState::kReconnecting) {
    ROS_WARN_THROTTLE(5.0, "psoloc_ros_node: reconnecting to %s: %s", link_->server().c_str(),
                      why.c_str());
  }
}

void BridgeNode::on_watchdog(const ros::WallTimerEvent&) {
  bool restart = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    restart = restart_session_;
  }
  if (restart) open_session();
  std::lock_guard<std::mutex> lock(mutex_);
  publish_status_locked(nullptr);
}

bool BridgeNode::on_global_localization(std_srvs::Empty::Request&, std_srvs::Empty::Response&) {
  ROS_INFO("psoloc_ros_node: global_localization: the session searches the whole map again");
  {
    std::lock_guard<std::mutex> lock(mutex_);
    // The old pose is not trusted any more: no map->odom until verified, and not from
    // the answers to scans sent before.
    correction_.forget(in_flight_.empty() ? 0 : in_flight_.rbegin()->first);
  }
  const client::Status done = link_->relocalize();  // not under mutex_: one unary call
  if (!done.ok()) {
    // No session (the server is down or forgot it): a new one searches globally too.
    ROS_WARN("psoloc_ros_node: relocalize failed (%s); opening a new session",
             done.to_string().c_str());
    open_session();
  }
  return true;
}

void BridgeNode::on_initial_pose(
    const geometry_msgs::PoseWithCovarianceStamped::ConstPtr& message) {
  if (!message->header.frame_id.empty() && message->header.frame_id != params_.global_frame_id) {
    std::lock_guard<std::mutex> lock(mutex_);
    ++bad_messages_;
    ROS_WARN("psoloc_ros_node: initialpose in frame '%s' ignored: expected '%s' (the map frame)",
             message->header.frame_id.c_str(), params_.global_frame_id.c_str());
    return;
  }
  bridge::RosCovariance ros_covariance{};
  std::copy(message->pose.covariance.begin(), message->pose.covariance.end(),
            ros_covariance.begin());
  const client::Pose2 pose = to_pose2(message->pose.pose);
  const client::PoseCovariance covariance = bridge::from_ros_covariance(ros_covariance);
  const client::Status hinted = link_->set_pose_hint(pose, covariance);  // not under mutex_
  if (!hinted.ok()) {
    ROS_WARN("psoloc_ros_node: initialpose (%.3f, %.3f, %.3f) refused: %s", pose.x, pose.y,
             pose.theta, hinted.to_string().c_str());
    return;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  // Like AMCL, the operator's word replaces the old pose; unlike AMCL, no map->odom is
  // published from it until the scans confirm it. Scans sent before may still be
  // answered from the old pose: their estimates do not count.
  correction_.forget(in_flight_.empty() ? 0 : in_flight_.rbegin()->first);
  ROS_INFO("psoloc_ros_node: initialpose (%.3f, %.3f, %.3f): the server verifies it", pose.x,
           pose.y, pose.theta);
}

}  // namespace psoloc::ros_node
