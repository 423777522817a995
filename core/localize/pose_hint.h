#pragma once

// PoseHint: where an operator says the robot is (AMCL's /initialpose): a map pose
// with the 3x3 covariance of (x, y, theta). A localizer searches around it; the
// hint never becomes a verified pose by itself (GlobalLocalizer::set_pose_hint).
// The region moves with the odometry (the hint is about the robot, not the map);
// its covariance is kept as given (the odometry's own error is small against an
// operator's click).

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "core/common/random.h"
#include "core/common/result.h"
#include "core/geometry/pose2.h"
#include "core/localize/localizer.h"
#include "core/map/search_space.h"

namespace psoloc {

class PoseHint {
 public:
  // Checks the hint: a finite pose inside the map's free space, a finite, symmetric,
  // positive definite covariance. The message names the field, e.g.
  // "pose_hint.covariance is not positive definite (a zero variance pins nothing down)".
  static Result<PoseHint> create(const Pose2& pose, const PoseCovariance& covariance,
                                 const SearchSpace& space);

  const Pose2& pose() const { return pose_; }
  const PoseCovariance& covariance() const { return covariance_; }

  // The robot moved by `delta` (robot frame): so does the hinted region.
  void move(const Pose2& delta) { pose_ = pose_ * delta; }
  // Squared Mahalanobis distance of `pose` from the hint (heading wrapped).
  double mahalanobis2(const Pose2& pose) const;
  // True when `pose` is inside the hint's 99 % region (chi-square, 3 dof).
  bool contains(const Pose2& pose) const;
  // A pose drawn from the hint's Gaussian.
  Pose2 sample(Rng& rng) const;
  // Area of the hint's 99 % (x, y) ellipse, m^2: how much of the map it covers.
  double area_m2() const;

 private:
  PoseHint(const Pose2& pose, const PoseCovariance& covariance);

  Pose2 pose_;
  PoseCovariance covariance_;
  Eigen::Matrix3d information_;  // covariance^-1
  Eigen::Matrix3d cholesky_l_;   // covariance = L L^T
};

}  // namespace psoloc
