#pragma once

// What the ROS side publishes for one psoloc estimate, without ROS types:
//  - amcl_pose only for a verified (LOCALIZED) pose: psoloc's promise. AMCL publishes
//    its best guess always; psoloc does not hand a planner a pose it could not verify.
//  - the covariance in ROS's 6x6 layout (x, y, z, roll, pitch, yaw), psoloc's own
//    when the estimate carries one, else the documented fallback below.
//  - the hypotheses as a pose cloud (AMCL's particlecloud): every surviving
//    hypothesis, or the single pose when there is no hypothesis list.
//  - a diagnostic level and key/values for psoloc/status.

#include <array>
#include <string>
#include <utility>
#include <vector>

#include "psoloc/client/types.h"

namespace psoloc::bridge {

// geometry_msgs/PoseWithCovariance's covariance: row-major 6x6 over
// (x, y, z, rotation about x, about y, about z); m^2, m*rad, rad^2.
using RosCovariance = std::array<double, 36>;

// psoloc's (x, y, theta) covariance placed into the x, y and yaw rows/columns; the
// z/roll/pitch entries stay 0, as AMCL leaves them.
RosCovariance to_ros_covariance(const client::PoseCovariance& covariance);
// The inverse, for /initialpose: the x, y and yaw rows/columns of a 6x6 covariance.
client::PoseCovariance from_ros_covariance(const RosCovariance& covariance);

// Used when an estimate carries no covariance (ROS params of the node).
struct FallbackCovariance {
  double xy_variance_m2 = 0.0025;      // (0.05 m)^2: psoloc's verified-pose tolerance scale
  double yaw_variance_rad2 = 0.00076;  // (~1.6 deg)^2
};

// diagnostic_msgs/DiagnosticStatus levels.
enum class DiagnosticLevel { kOk = 0, kWarn = 1, kError = 2, kStale = 3 };

struct EstimatePublication {
  bool publish_pose = false;  // amcl_pose and the map->odom update
  client::Pose2 pose;
  RosCovariance covariance{};
  bool covariance_is_fallback = false;
  std::vector<client::Pose2> cloud;  // may be empty (no pose, no hypotheses)
  DiagnosticLevel level = DiagnosticLevel::kError;
  std::string message;  // status name, e.g. "LOCALIZED"; "REJECTED: <reason>" for a refused scan
  std::vector<std::pair<std::string, std::string>> values;  // for psoloc/status
};

// `latency_ms`: scan message in -> this estimate, measured by the node.
EstimatePublication plan_publication(const client::PoseEstimate& estimate,
                                     const FallbackCovariance& fallback, double latency_ms);

DiagnosticLevel diagnostic_level(client::LocalizationStatus status);

}  // namespace psoloc::bridge
