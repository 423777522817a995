#include "core/localize/pose_fusion.h"

#include <Eigen/Cholesky>

#include "core/geometry/angle.h"
#include "core/localize/pose_covariance.h"

namespace psoloc {
namespace {

Eigen::Vector3d difference(const Pose2& to, const Pose2& from) {
  return {to.x - from.x, to.y - from.y, angle_diff(to.theta, from.theta)};
}

}  // namespace

FusedPose predict_fused(const FusedPose& fused, const Pose2& delta, const OdometryNoise& noise) {
  FusedPose out = fused;
  out.covariance = propagate_covariance(fused.covariance, fused.pose, delta, noise);
  out.pose = fused.pose * delta;
  return out;
}

double innovation_nees(const FusedPose& fused, const Pose2& measured,
                       const PoseCovariance& measured_covariance) {
  const Eigen::Vector3d e = difference(measured, fused.pose);
  const Eigen::LDLT<Eigen::Matrix3d> s(fused.covariance + measured_covariance);
  return e.dot(s.solve(e));
}

FusedPose fuse_measurement(const FusedPose& prior, const Pose2& measured,
                           const PoseCovariance& measured_covariance) {
  // Gain form, K = P (P + R)^-1: stable when R is huge along an unseen direction
  // (the search space's prior variance), where the information form would add ~0.
  const Eigen::Matrix3d s = prior.covariance + measured_covariance;
  const Eigen::Matrix3d gain = s.ldlt().solve(prior.covariance).transpose();
  const Eigen::Vector3d step = gain * difference(measured, prior.pose);
  FusedPose out;
  out.pose = Pose2(prior.pose.x + step.x(), prior.pose.y + step.y(),
                   normalize_angle(prior.pose.theta + step.z()));
  // Joseph form: symmetric positive definite whatever the rounding.
  const Eigen::Matrix3d a = Eigen::Matrix3d::Identity() - gain;
  const Eigen::Matrix3d p =
      a * prior.covariance * a.transpose() + gain * measured_covariance * gain.transpose();
  out.covariance = 0.5 * (p + p.transpose());
  out.measurements = prior.measurements + 1;
  return out;
}

}  // namespace psoloc
