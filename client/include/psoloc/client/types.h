#pragma once

// Plain data types of the streaming API, mirroring proto/psoloc/v1/types.proto and
// PoseEstimate. Frames: "map" is the map's frame, "robot" the robot's body frame
// (x forward, y left), "laser" a laser's own frame.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace psoloc::client {

// A rigid 2D pose or motion (SE(2)); see se2.h for composition.
struct Pose2 {
  double x = 0.0;      // m
  double y = 0.0;      // m
  double theta = 0.0;  // rad, counter-clockwise
};

// Robot motion since the previous scan, in the robot frame at the previous scan.
struct OdometryDelta {
  double dx_m = 0.0;        // forward
  double dy_m = 0.0;        // left
  double dtheta_rad = 0.0;  // counter-clockwise
};

// One laser's readings (sensor_msgs/LaserScan semantics): beam i points at
// angle_min_rad + i * angle_increment_rad in the laser frame.
struct Laser {
  Pose2 mount;  // laser frame in the robot frame
  double angle_min_rad = 0.0;
  double angle_increment_rad = 0.0;  // > 0
  double range_min_m = 0.0;          // a reading below it is no return
  double range_max_m = 0.0;          // a reading at or beyond it is no return
  std::vector<float> ranges_m;       // NaN / inf are legal and mean no return
};

// One or more lasers fired at (about) the same time.
struct Scan {
  double timestamp_s = 0.0;  // the scan's own clock; echoed in the estimate
  std::vector<Laser> lasers;
};

enum class LocalizationStatus {
  kUnspecified,
  kNeedMoreData,  // no verified pose yet: waiting for motion
  kLocalized,     // verified by the ALM integrity check
  kUnverified,    // best estimate; the check failed after the capped repeats
  kLost,          // re-initializing (kidnapped robot)
  kAmbiguous,     // several places fit the data about equally: no pose is promised
  // The server refused this scan (PoseEstimate::rejection names the field); the
  // session goes on and the scan's odometry is carried to the next one.
  kRejected,
};

std::string_view to_string(LocalizationStatus status);

// The verified pose of an earlier scan (the first scan of an Algorithm 4 pair).
struct AnchorPose {
  double timestamp_s = 0.0;
  Pose2 pose;  // map frame
};

// A pose's uncertainty: the 3x3 covariance of (x, y, theta) in the map frame,
// row-major (xx, xy, xt, yx, yy, yt, tx, ty, tt), units m^2, m*rad, rad^2.
using PoseCovariance = std::array<double, 9>;

// One place the robot may be, with the evidence for it (multi-hypothesis ALM).
struct PoseHypothesis {
  Pose2 pose;  // map frame
  PoseCovariance covariance{};
  double evidence = 0.0;  // accumulated evidence score (higher is better)
  double share = 0.0;     // this hypothesis' share of all the evidence, in [0, 1]
};

// The server's answer to one scan.
struct PoseEstimate {
  uint64_t sequence = 0;     // the Session::send() this answers
  double timestamp_s = 0.0;  // that scan's timestamp
  LocalizationStatus status = LocalizationStatus::kUnspecified;
  bool has_pose = false;
  Pose2 pose;                // map frame
  double fitness_m = 0.0;    // Eq. (3)
  uint32_t repeats = 0;      // ALM reruns
  uint64_t evaluations = 0;  // fitness evaluations
  double compute_ms = 0.0;
  uint32_t dropped = 0;  // older scans the server coalesced into this one
  std::optional<AnchorPose> anchor;
  std::optional<PoseCovariance> covariance;  // of `pose`, when the server can say
  // The surviving hypotheses, best first: always filled when kAmbiguous; may hold
  // the single dominant one otherwise.
  std::vector<PoseHypothesis> hypotheses;
  // Why the server refused the scan, naming the field; set only with kRejected.
  std::string rejection;
};

}  // namespace psoloc::client
