#include "core/localize/pose_hint.h"

#include <cmath>
#include <string>

namespace psoloc {
namespace {

// The 99 % quantile of the chi-square distribution: 3 dof for the (x, y, theta)
// gate, 2 dof for the (x, y) ellipse's area.
constexpr double kChiSquare3Dof99 = 11.344866730144373;
constexpr double kChiSquare2Dof99 = 9.210340371976184;

}  // namespace

Result<PoseHint> PoseHint::create(const Pose2& pose, const PoseCovariance& covariance,
                                  const SearchSpace& space) {
  if (!std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.theta)) {
    return make_error("pose_hint.pose is not finite");
  }
  if (!covariance.allFinite()) return make_error("pose_hint.covariance is not finite");
  const double scale = covariance.cwiseAbs().maxCoeff();
  if ((covariance - covariance.transpose()).cwiseAbs().maxCoeff() > 1e-9 * scale) {
    return make_error("pose_hint.covariance is not symmetric");
  }
  const Eigen::LLT<Eigen::Matrix3d> llt(covariance);
  if (llt.info() != Eigen::Success || covariance.diagonal().minCoeff() <= 0.0) {
    return make_error(
        "pose_hint.covariance is not positive definite (every variance of x, y and theta must "
        "be > 0: a zero variance would pin the pose down without evidence)");
  }
  if (!space.contains(pose.translation())) {
    return make_error("pose_hint.pose (" + std::to_string(pose.x) + ", " + std::to_string(pose.y) +
                      ") is outside the map's free space (is it in the map frame?)");
  }
  return PoseHint(Pose2(pose.x, pose.y, normalize_angle(pose.theta)), covariance);
}

PoseHint::PoseHint(const Pose2& pose, const PoseCovariance& covariance)
    : pose_(pose), covariance_(covariance) {
  const Eigen::LLT<Eigen::Matrix3d> llt(covariance_);
  cholesky_l_ = llt.matrixL();
  information_ = llt.solve(Eigen::Matrix3d::Identity());
}

double PoseHint::mahalanobis2(const Pose2& pose) const {
  const Eigen::Vector3d d(pose.x - pose_.x, pose.y - pose_.y, angle_diff(pose.theta, pose_.theta));
  return d.dot(information_ * d);
}

bool PoseHint::contains(const Pose2& pose) const { return mahalanobis2(pose) <= kChiSquare3Dof99; }

Pose2 PoseHint::sample(Rng& rng) const {
  const Eigen::Vector3d z(rng.normal(), rng.normal(), rng.normal());
  const Eigen::Vector3d d = cholesky_l_ * z;
  return {pose_.x + d.x(), pose_.y + d.y(), normalize_angle(pose_.theta + d.z())};
}

double PoseHint::area_m2() const {
  const double det_xy =
      covariance_(0, 0) * covariance_(1, 1) - covariance_(0, 1) * covariance_(1, 0);
  return M_PI * kChiSquare2Dof99 * std::sqrt(std::max(det_xy, 0.0));
}

}  // namespace psoloc
