#pragma once

// Localizer: the session API. It takes one (scan, odometry delta) at a time and
// returns a pose estimate with its verification status. It does no I/O, so the
// offline tool, the gRPC server and the tests all drive the same object.

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/geometry/pose2.h"
#include "core/scan/scan.h"

namespace psoloc {

enum class LocalizationStatus {
  kNeedMoreData,  // no verified pose yet: waiting for enough motion to form an ALM pair
  kLocalized,     // verified by the ALM integrity check (or plain optimizer with ALM off)
  kUnverified,    // best estimate, but the check failed after the capped repeats
  kLost,          // too many consecutive unverified scans: re-initializing (Algorithm 4)
  // The data fit several distinct places about equally well (a symmetric room, twin
  // alcoves): no pose is promised; `hypotheses` lists the candidates.
  kAmbiguous,
  // The scan was refused before localization (`rejection` names the field): made at
  // the edges that check input (the server, a remote localizer), never by process().
  kRejected,
};

// The number of LocalizationStatus values, for per-status tables.
inline constexpr int kLocalizationStatusCount = 6;

std::string to_string(LocalizationStatus status);

// The verified pose of an earlier scan, reported once an Algorithm 4 pair is
// accepted: the pair's first scan gets its pose this way.
struct AnchorEstimate {
  double timestamp_s = 0.0;
  Pose2 pose;
};

// A pose's uncertainty in the map frame: the 3x3 covariance of (x, y, theta),
// units m^2, m*rad, rad^2.
using PoseCovariance = Eigen::Matrix3d;

// One place the robot may be, with the evidence for it (multi-hypothesis ALM).
struct PoseHypothesis {
  Pose2 pose;  // map frame
  PoseCovariance covariance = PoseCovariance::Zero();
  double evidence = 0.0;  // accumulated evidence score (higher is better)
  double share = 0.0;     // this hypothesis' share of all the evidence, in [0, 1]
};

struct LocalizationResult {
  LocalizationStatus status = LocalizationStatus::kNeedMoreData;
  bool has_pose = false;    // false only while kNeedMoreData / kLost with nothing to report
  Pose2 pose;               // map frame
  double fitness = 0.0;     // Eq. (3) at `pose`, m
  int repeats = 0;          // ALM reruns (dispersions) for this scan
  int64_t evaluations = 0;  // fitness evaluations for this scan
  double compute_ms = 0.0;  // wall time spent in process()
  std::optional<AnchorEstimate> anchor;
  // Set on every estimate with a pose once the localizer can say how sure it is.
  std::optional<PoseCovariance> covariance;
  // The surviving hypotheses, best first: always filled when kAmbiguous; may hold
  // the single dominant one otherwise. Empty when the localizer keeps none.
  std::vector<PoseHypothesis> hypotheses;
  // Why the scan was refused, naming the field; set only with kRejected.
  std::string rejection;
  // Candidate poses and best fitness per iteration of the last optimizer run, for
  // rendering the swarm and convergence plots (filled when record_swarm is set).
  std::vector<Pose2> swarm;
  std::vector<double> convergence;
};

class Localizer {
 public:
  virtual ~Localizer() = default;
  // odometry_delta: the robot's motion since the previous scan given to this
  // localizer, expressed in the robot frame at that previous scan (ignored for the
  // first scan). The scan must be valid (see validate(Scan)).
  virtual LocalizationResult process(const Scan& scan, const Pose2& odometry_delta) = 0;
  // Forgets everything: the next scan starts a new global localization.
  virtual void reset() = 0;
  // A pose hint (AMCL's /initialpose): the robot is about at `pose` (map frame, at
  // the next scan) with this covariance. Forgets the current pose and searches
  // around the hint; the hint is never reported as verified unless the scans
  // confirm it (see the implementation). An error names the field for a bad hint;
  // localizers without a hinted search (the paper's pair localizer, the baselines)
  // refuse with an error saying so, and keep their state.
  virtual Status set_pose_hint(const Pose2& pose, const PoseCovariance& covariance);
};

}  // namespace psoloc
