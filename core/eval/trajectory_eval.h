#pragma once

// Trajectory evaluation against the public benchmarks: TUM trajectories (what
// `psoloc localize --out` writes), reference poses (reference_poses/*.gfs_reference.txt)
// and Kümmerle et al.'s relations ("On measuring the accuracy of SLAM algorithms",
// Autonomous Robots 2009). Poses are matched by timestamp: TUM timestamps are the
// scans' ipc timestamps. The default 10 us tolerance matches the logs' µs
// timestamps (TUM files carry 6 decimals); 1 ms would pair wrong scans on intel.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/geometry/pose2.h"

namespace psoloc {

struct StampedPose {
  double timestamp_s = 0.0;
  Pose2 pose;
};

// A trajectory sorted by timestamp.
using Trajectory = std::vector<StampedPose>;

// TUM: `t x y z qx qy qz qw` per line, `#` comments; yaw from the quaternion (z
// and roll/pitch ignored). Errors name the file and line.
Result<Trajectory> parse_tum_trajectory(const std::string& text, const std::string& name);
Result<Trajectory> read_tum_trajectory(const std::filesystem::path& path);
// The inverse: one `t x y 0 0 0 qz qw` line per pose (a yaw-only quaternion), in
// the given order, timestamps and positions with 6 decimals (µs, µm).
std::string format_tum_trajectory(const Trajectory& trajectory);
// Writes format_tum_trajectory to `path`; the error names the file.
Status write_tum_trajectory(const Trajectory& trajectory, const std::filesystem::path& path);

// reference_poses/<name>.gfs_reference.txt:
// `scan_index ipc_timestamp ref_x ref_y ref_theta odom_x odom_y odom_theta gfs_ts`.
// Returns the ref_* poses, keyed by ipc_timestamp.
Result<Trajectory> parse_reference_poses(const std::string& text, const std::string& name);
Result<Trajectory> read_reference_poses(const std::filesystem::path& path);

// Kümmerle relation: the pose at t2 in the robot frame at t1.
struct Relation {
  double t1_s = 0.0;
  double t2_s = 0.0;
  Pose2 motion;
};
// `t1 t2 x y z roll pitch yaw` per line (z, roll, pitch ignored).
Result<std::vector<Relation>> parse_relations(const std::string& text, const std::string& name);
Result<std::vector<Relation>> read_relations(const std::filesystem::path& path);

// The pose whose timestamp is within tolerance_s of t (the nearest), if any.
// O(log n): the trajectory must be sorted.
std::optional<Pose2> find_pose(const Trajectory& trajectory, double t_s, double tolerance_s);

struct ErrorStats {
  size_t count = 0;
  double mean = 0.0;
  double stddev = 0.0;  // population standard deviation
  double max = 0.0;
  double rmse = 0.0;
};
ErrorStats error_stats(const std::vector<double>& values);

struct AbsoluteErrors {
  size_t estimated = 0;      // poses in the estimate
  size_t reference = 0;      // poses in the reference
  size_t matched = 0;        // estimate poses with a reference pose at the same time
  Pose2 alignment;           // applied to the estimate (identity when not aligned)
  ErrorStats translation_m;  // |p_est - p_ref|
  ErrorStats rotation_rad;   // |yaw_est - yaw_ref|
};

// Absolute errors on the matched poses. With align, the estimate is first mapped
// by the SE(2) transform that best fits it onto the reference in the least-squares
// sense (2D Umeyama / Kabsch, no scale), for estimates in another frame.
// Fails when no pose matches (or fewer than 2 with align).
Result<AbsoluteErrors> absolute_errors(const Trajectory& estimate, const Trajectory& reference,
                                       bool align, double tolerance_s = 1e-5);

// The SE(2) transform T minimising sum |T * from_i - to_i|^2 (Umeyama 1991, no scale).
// Needs at least 2 points, not all equal.
Result<Pose2> fit_se2(const std::vector<Eigen::Vector2d>& from,
                      const std::vector<Eigen::Vector2d>& to);

struct RelationErrors {
  size_t relations = 0;   // pairs in the file
  size_t evaluated = 0;   // pairs where both scans have an estimated pose
  double coverage = 0.0;  // evaluated / relations
  // Pairs with both times inside the estimate's [first, last] timestamps. A run on a
  // slice of a log can only cover these: 3000 Intel scans span 541 of its 2984 pairs.
  size_t within_span = 0;
  double span_coverage = 0.0;  // evaluated / within_span
  ErrorStats translation_m;    // | t(est_rel) - t(ref_rel) | per pair
  ErrorStats rotation_rad;     // | yaw(est_rel) - yaw(ref_rel) | per pair
};

// Kümmerle's metric: for each relation whose two timestamps both have a pose
// (within tolerance_s), est_rel = est(t1)^-1 * est(t2) against the relation. The
// metricEvaluator's translational error is the norm of the translation difference
// and its rotational error the absolute wrapped yaw difference. Frame-free: no
// alignment is needed.
RelationErrors relation_errors(const Trajectory& estimate, const std::vector<Relation>& relations,
                               double tolerance_s = 1e-5);

// How many of a log's scans have a pose: the target's "coverage of the scans".
struct ScanCoverage {
  size_t scans = 0;      // scan times given
  size_t with_pose = 0;  // of those, with a pose in the estimate (within tolerance_s)
  double coverage = 0.0;
};
ScanCoverage scan_coverage(const Trajectory& estimate, const std::vector<double>& scan_times_s,
                           double tolerance_s = 1e-5);

}  // namespace psoloc
