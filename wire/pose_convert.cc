#include "wire/pose_convert.h"

#include "rules/scan_rules.h"
#include "wire/field_check.h"

namespace psoloc {

using convert::check_finite;
using convert::field;

v1::Pose2 to_proto(const Pose2& pose) {
  v1::Pose2 out;
  out.set_x(pose.x);
  out.set_y(pose.y);
  out.set_theta(pose.theta);
  return out;
}

Result<Pose2> from_proto(const v1::Pose2& pose, const std::string& path) {
  PSOLOC_RETURN_IF_ERROR(check_finite(pose.x(), field(path, "x")));
  PSOLOC_RETURN_IF_ERROR(check_finite(pose.y(), field(path, "y")));
  PSOLOC_RETURN_IF_ERROR(check_finite(pose.theta(), field(path, "theta")));
  return Pose2(pose.x(), pose.y(), normalize_angle(pose.theta()));
}

v1::OdometryDelta to_odometry_proto(const Pose2& delta) {
  v1::OdometryDelta out;
  out.set_dx(delta.x);
  out.set_dy(delta.y);
  out.set_dtheta(delta.theta);
  return out;
}

Result<Pose2> from_proto(const v1::OdometryDelta& delta, const std::string& path) {
  if (scan_rules::Refusal r =
          scan_rules::check_odometry(delta.dx(), delta.dy(), delta.dtheta(), path)) {
    return make_error(*r);
  }
  return Pose2(delta.dx(), delta.dy(), normalize_angle(delta.dtheta()));
}

void to_proto(const PoseCovariance& covariance, google::protobuf::RepeatedField<double>* out) {
  out->Clear();
  out->Reserve(9);
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 3; ++col) out->AddAlreadyReserved(covariance(row, col));
  }
}

Result<PoseCovariance> from_proto(const google::protobuf::RepeatedField<double>& covariance,
                                  const std::string& path) {
  if (covariance.size() != 9) {
    return make_error(path + " has " + std::to_string(covariance.size()) +
                      " values, must be 9 (3x3 row-major)");
  }
  PoseCovariance out;
  for (int i = 0; i < 9; ++i) {
    PSOLOC_RETURN_IF_ERROR(
        check_finite(covariance.Get(i), convert::indexed(path, static_cast<size_t>(i))));
    out(i / 3, i % 3) = covariance.Get(i);
  }
  return out;
}

}  // namespace psoloc
