#include "ros/bridge/estimate_publication.h"

#include <algorithm>
#include <cctype>
#include <cstdio>

namespace psoloc::bridge {

namespace {

// The (x, y, theta) index of psoloc's covariance in ROS's (x, y, z, roll, pitch, yaw).
constexpr std::array<size_t, 3> kRosIndex = {0, 1, 5};

std::string number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", value);
  return buffer;
}

// Stamps keep microseconds: ROS stamps are seconds since 1970.
std::string stamp(double seconds) {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.6f", seconds);
  return buffer;
}

}  // namespace

RosCovariance to_ros_covariance(const client::PoseCovariance& covariance) {
  RosCovariance out{};
  for (size_t r = 0; r < 3; ++r) {
    for (size_t c = 0; c < 3; ++c) out[kRosIndex[r] * 6 + kRosIndex[c]] = covariance[r * 3 + c];
  }
  return out;
}

client::PoseCovariance from_ros_covariance(const RosCovariance& covariance) {
  client::PoseCovariance out{};
  for (size_t r = 0; r < 3; ++r) {
    for (size_t c = 0; c < 3; ++c) out[r * 3 + c] = covariance[kRosIndex[r] * 6 + kRosIndex[c]];
  }
  return out;
}

DiagnosticLevel diagnostic_level(client::LocalizationStatus status) {
  using S = client::LocalizationStatus;
  switch (status) {
    case S::kLocalized:
      return DiagnosticLevel::kOk;
    case S::kNeedMoreData:
    case S::kUnverified:
    case S::kAmbiguous:
    case S::kRejected:  // one bad scan; the node reports it and goes on
      return DiagnosticLevel::kWarn;
    case S::kLost:
    case S::kUnspecified:
      return DiagnosticLevel::kError;
  }
  return DiagnosticLevel::kError;
}

EstimatePublication plan_publication(const client::PoseEstimate& estimate,
                                     const FallbackCovariance& fallback, double latency_ms) {
  EstimatePublication out;
  out.level = diagnostic_level(estimate.status);
  // Upper case, as the CLI's reports and the proto's enum spell statuses.
  out.message = std::string(client::to_string(estimate.status));
  std::transform(out.message.begin(), out.message.end(), out.message.begin(),
                 [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  if (estimate.status == client::LocalizationStatus::kRejected && !estimate.rejection.empty()) {
    out.message += ": " + estimate.rejection;  // the diagnostic names the bad field
  }
  out.publish_pose = estimate.status == client::LocalizationStatus::kLocalized && estimate.has_pose;
  out.pose = estimate.pose;
  if (estimate.covariance) {
    out.covariance = to_ros_covariance(*estimate.covariance);
  } else {
    client::PoseCovariance diagonal{};
    diagonal[0] = diagonal[4] = fallback.xy_variance_m2;
    diagonal[8] = fallback.yaw_variance_rad2;
    out.covariance = to_ros_covariance(diagonal);
    out.covariance_is_fallback = true;
  }
  for (const client::PoseHypothesis& h : estimate.hypotheses) out.cloud.push_back(h.pose);
  if (out.cloud.empty() && estimate.has_pose) out.cloud.push_back(estimate.pose);
  out.values = {
      {"status", out.message},
      {"sequence", std::to_string(estimate.sequence)},
      {"stamp", stamp(estimate.timestamp_s)},
      {"hypotheses", std::to_string(estimate.hypotheses.size())},
      {"fitness_m", number(estimate.fitness_m)},
      {"repeats", std::to_string(estimate.repeats)},
      {"compute_ms", number(estimate.compute_ms)},
      {"latency_ms", number(latency_ms)},
      {"dropped", std::to_string(estimate.dropped)},
      {"covariance", out.covariance_is_fallback ? "fallback" : "psoloc"},
  };
  return out;
}

}  // namespace psoloc::bridge
