#pragma once

// Pose covariance: how sure an estimate is, as the 3x3 covariance of (x, y, theta)
// in the map frame (LocalizationResult::covariance, PoseHypothesis::covariance).
//
// Scan matching (PSO / GA / GEO / ALM / the global search): a Laplace approximation
// at the minimum of Eq. (3). Each wall point i is a residual r_i = d(pose * p_i), the
// distance to the nearest wall, whose Jacobian is n_i^T [I | dR/dtheta p_i] with n_i
// the wall normal. Eq. (3) is a mean of |r_i| (an L1 fit, not least squares), so the
// covariance is the M-estimator's: (1 / g(0)^2) (sum J_i^T J_i)^-1 over the directions
// at least two points see (seen_information), where g is the
// density of the unsigned residuals at 0, estimated from the residuals at the
// minimum themselves (the beam noise as this scan shows it; see scan_information).
// Directions the scan cannot see (along a corridor) are bounded by the search space:
// a uniform prior over it, so their variance is finite and honest. A global search's
// match is also checked against its cost (match_pose_covariance): an L1 cost can be
// flat on one side of its minimum where the approximation says it is steep.
//
// MCL: the weighted spread of the particles. Dead reckoning: propagated through
// each odometry step with the odometry noise model.

#include <Eigen/Core>
#include <optional>
#include <span>

#include "core/fitness/fitness.h"
#include "core/geometry/pose2.h"
#include "core/localize/localizer.h"
#include "core/localize/odometry_motion_model.h"
#include "core/map/search_space.h"

namespace psoloc {

// The information (inverse covariance) a scan gives about the pose, in units of
// the residual scale: sum J_i^T N_i J_i over the wall points that count (not
// truncated away), and the residual scale itself.
struct ScanInformation {
  Eigen::Matrix3d unit_information = Eigen::Matrix3d::Zero();  // 1/m^2 per unit scale^2
  double residual_scale_m = 0.0;  // 1 / g(0): the L1 fit's effective residual std, m
  int points = 0;                 // wall points that contributed
};

// O(points): nine distance lookups per point (the wall normal from the Hessian of
// d^2 / 2, which is smooth across the wall where d itself has a kink).
ScanInformation scan_information(const NearestWallDistance& distance,
                                 std::span<const Eigen::Vector2f> robot_points, const Pose2& pose,
                                 double truncate_m);

// `unit_information` without the position directions that fewer than two points
// see (their information dropped, the couplings with them too): what a search fits
// exactly with one point is no evidence of where the robot is.
Eigen::Matrix3d seen_information(const Eigen::Matrix3d& unit_information);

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

// `laplace` (the Laplace covariance of a match at `pose`, residual scale a) with
// each axis whose two sides the scan's cost grows slower on than the approximation
// says (at two sigma) widened to what the growth shows, up to max_variance.
PoseCovariance checked_against_the_fitness(const ScanFitness& fitness, const Pose2& pose,
                                           const PoseCovariance& laplace, double residual_scale_m,
                                           double max_variance);

// scan_pose_covariance of a pose that is a minimum of `fitness` (a global search's
// match), checked against the cost around it (checked_against_the_fitness).
std::optional<PoseCovariance> match_pose_covariance(const ScanFitness& fitness, const Pose2& pose);

// Fills result->covariance (when it has a pose) and every hypothesis' covariance
// with scan_pose_covariance on `fitness`: the one way a scan matcher says how sure
// each of its poses is.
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
