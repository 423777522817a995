#pragma once

// Pose covariance: how sure an estimate is, as the 3x3 covariance of (x, y, theta)
// in the map frame (LocalizationResult::covariance, PoseHypothesis::covariance).
//
// Scan matching (PSO / GA / GEO / ALM / the global search): a Laplace approximation
// at the minimum of Eq. (3). Each wall point i is a residual r_i = d(pose * p_i), the
// distance to the nearest wall, whose Jacobian is n_i^T [I | dR/dtheta p_i] with n_i
// the wall normal. Eq. (3) is a mean of |r_i| (an L1 fit, not least squares), so the
// covariance is the M-estimator's sandwich C^-1 (sum J_i^T J_i) C^-1, C = sum J_i^T
// J_i / a_i, over the directions at least two points see (seen_information), where
// a_i = 1 / g_i(0), g_i the density of point i's unsigned residual at 0. The scales
// come from the residuals at the minimum themselves (the beam noise as this scan
// shows it), as a line in the point's depth (ResidualScale): a range error moves a
// far wall's point more than a near one's. One scale for all points was the near
// walls' and made sigma about 5x too small along a corridor, which only the far
// walls see (office, single 270 deg laser, +-1 %, random path 0.3 m from a wall, run
// seed 3000014: NEES 28 over 161 scan matches, 23 of it along the corridor; 3.6
// with the depth's scales; all random paths at seed 3: mean NEES 4.7 -> 2.1).
// Directions the scan cannot see (along a corridor) are bounded by the search space:
// a uniform prior over it, so their variance is finite and honest. A global search's
// match is also checked against its cost (match_pose_covariance): an L1 cost can be
// flat on one side of its minimum where the approximation says it is steep.
//
// Continuous tracking (Eq. 3 + a motion prior): the scan's information and the
// prediction's covariance together (TrackedFit), the prediction moved on with the
// share of the odometry noise model the track's corrections show
// (odometry_noise_scale.h).
//
// MCL: the weighted spread of the particles. Dead reckoning: propagated through
// each odometry step with the odometry noise model.

#include <Eigen/Core>
#include <algorithm>
#include <optional>
#include <span>

#include "core/fitness/fitness.h"
#include "core/geometry/pose2.h"
#include "core/localize/localizer.h"
#include "core/localize/motion_prior.h"
#include "core/localize/odometry_motion_model.h"
#include "core/map/search_space.h"

namespace psoloc {

// How far a scan's residuals scatter, as a function of the wall point's depth: the
// distance of its wall's line from the robot along the wall normal, |n . (q - t)|
// (from the robot, not the laser: the mounts are centimetres off it). A beam's range error r * e
// (Eq. 5: e in +-pcL) moves its end along the normal by r cos(incidence) e = depth * e, so the
// scatter grows with depth, and a constant range noise (a real scanner, the map's own error) is the
// part at depth 0.
struct ResidualScale {
  double at_robot_m = 0.0;  // 1 / g(0) of a wall through the robot, m
  double per_depth = 0.0;   // growth of 1 / g(0) per metre of depth (m/m)
  // Never below 1 mm: a residual is not resolved finer (the float ranges, the
  // distance field's interpolation), and one point must not weigh without limit.
  double at(double depth_m) const { return std::max(1e-3, at_robot_m + per_depth * depth_m); }
};

// Tukey's resistant line through the (depth, |residual|) pairs, as scales 1 / g(0):
// robust to the outliers and to the points a fit pulled to zero. O(n log n).
ResidualScale fit_residual_scale(std::span<const double> depths_m,
                                 std::span<const double> residuals_m);

// The information a scan gives about the pose: per point i (not truncated away)
// J_i^T N_i J_i, summed plain (unit_information: an eigenvalue counts the points that
// see that direction) and over the point's residual scale a_i (curvature, 1/m: the
// Hessian of the summed expected |r_i|, n x Eq. 3, at the minimum).
struct ScanInformation {
  Eigen::Matrix3d unit_information = Eigen::Matrix3d::Zero();  // dimensionless (1/m^2 per m^2)
  Eigen::Matrix3d curvature = Eigen::Matrix3d::Zero();         // 1/m
  ResidualScale residual_scale;  // this scan's, from its residuals at the pose
  int points = 0;                // wall points that contributed
};

// O(points): nine distance lookups per point (the wall normal from the Hessian of
// d^2 / 2, which is smooth across the wall where d itself has a kink), and the
// residual scale (fit_residual_scale) from the residuals at `pose` themselves.
ScanInformation scan_information(const NearestWallDistance& distance,
                                 std::span<const Eigen::Vector2f> robot_points, const Pose2& pose,
                                 double truncate_m);

// `unit_information` without the position directions that fewer than two points
// see (their information dropped, the couplings with them too): what a search fits
// exactly with one point is no evidence of where the robot is.
Eigen::Matrix3d seen_information(const Eigen::Matrix3d& unit_information);

// The information (inverse covariance) of the Eq. (3) fit on the directions
// seen_information() keeps: the L1 M-estimator's sandwich, curvature U^+ curvature
// (U the unit information); curvature = U / a when every point has scale a.
Eigen::Matrix3d seen_sandwich_information(const ScanInformation& info);

// The prior variance of a pose known only to lie in `space`: a uniform distribution
// over its bounding box and over all headings (var = L^2 / 12, (2 pi)^2 / 12).
Eigen::Vector3d uniform_prior_variance(const SearchSpace& space);

// (information + diag(1 / prior_variance))^-1, symmetric positive definite. An
// infinite prior variance adds nothing; with a singular information and no prior the
// unseen direction's variance is capped at a huge finite value.
PoseCovariance covariance_from_information(const Eigen::Matrix3d& information,
                                           const Eigen::Vector3d& prior_variance);

// The Laplace covariance of a scan match at `pose` (the minimum of `fitness`), or
// none when fewer than three wall points count. `space` (may be null) bounds the
// unseen directions.
std::optional<PoseCovariance> scan_pose_covariance(const ScanFitness& fitness, const Pose2& pose);

// `laplace` (the Laplace covariance of a match at `pose`) with each axis whose two
// sides the scan's cost grows slower on than `curvature` (ScanInformation, on the
// seen directions) says, at two sigma, widened to what the growth shows, up to
// max_variance.
PoseCovariance checked_against_the_fitness(const ScanFitness& fitness, const Pose2& pose,
                                           const PoseCovariance& laplace,
                                           const Eigen::Matrix3d& curvature, double max_variance);

// scan_pose_covariance of a pose that is a minimum of `fitness` (a global search's
// match), checked against the cost around it (checked_against_the_fitness).
std::optional<PoseCovariance> match_pose_covariance(const ScanFitness& fitness, const Pose2& pose);
// The same with the information from `points` only (robot frame, a subset of the
// fitness's: those the pose explains), the cost check on all of them.
std::optional<PoseCovariance> match_pose_covariance(const ScanFitness& fitness, const Pose2& pose,
                                                    std::span<const Eigen::Vector2f> points);

// A tracked pose: the minimum of Eq. (3) + `prior` (motion_prior.h), the prior
// around a prediction whose error has covariance S. Linearized at the minimum, n x
// the objective's gradient is -s + (C + P) e - P e_pred, with s the scan's sign term
// (variance U), C its curvature and P = n x the prior's Hessian, so the pose's error
// is e = (C + P)^-1 (s + P e_pred) and its correction of the prediction e - e_pred =
// (C + P)^-1 (s - C e_pred). A direction the scan does not see keeps the prediction's.
struct TrackedFit {
  Eigen::Matrix3d sign_variance;  // U, on the directions seen_information() keeps
  Eigen::Matrix3d curvature;      // C, on the same
  Eigen::Matrix3d prior;          // P
  Eigen::Matrix3d inverse;        // (C + P)^-1

  // (C + P)^-1 (U + P S P) (C + P)^-1.
  PoseCovariance pose_covariance(const PoseCovariance& prediction) const;
  // The covariance of pose - prediction: (C + P)^-1 (U + C S C) (C + P)^-1.
  PoseCovariance correction_covariance(const PoseCovariance& prediction) const;
};

// The linearized fit of a tracked pose at `pose`; none with the prior off (the pose
// is then a plain scan match: scan_pose_covariance) or fewer than three wall points.
std::optional<TrackedFit> tracked_fit(const ScanFitness& fitness, const Pose2& pose,
                                      const MotionPrior& prior);

// Fills every hypothesis' covariance, and result->covariance when it has a pose
// and none yet, with scan_pose_covariance on `fitness`: the one way a scan matcher
// says how sure each of its poses is. A covariance already set (a fix's fused one, a
// track's with its prediction) knows more than the scan and stays.
void attach_scan_covariance(const ScanFitness& fitness, LocalizationResult* result);

// The weighted covariance of poses around `mean` (theta differences wrapped). The
// weights need not be normalized; all zero gives none.
std::optional<PoseCovariance> weighted_pose_covariance(std::span<const Pose2> poses,
                                                       std::span<const double> weights,
                                                       const Pose2& mean);

// Dead reckoning: the covariance of pose * delta given the covariance of pose, with
// the motion's own noise from the odometry model (variances alpha * motion^2,
// Probabilistic Robotics Table 5.6) added in the robot frame.
PoseCovariance propagate_covariance(const PoseCovariance& covariance, const Pose2& pose,
                                    const Pose2& delta, const OdometryNoise& noise);

}  // namespace psoloc
