#pragma once

// Pose2 / OdometryDelta <-> core Pose2, and a pose covariance <-> its 9 row-major values.

#include <string>

#include <google/protobuf/repeated_field.h>
#include "core/common/result.h"
#include "core/geometry/pose2.h"
#include "core/localize/localizer.h"

#include "psoloc/v1/types.pb.h"

namespace psoloc {

v1::Pose2 to_proto(const Pose2& pose);
// Rejects NaN / inf components, naming them from `path` ("map.grid.origin.x is NaN").
Result<Pose2> from_proto(const v1::Pose2& pose, const std::string& path);

v1::OdometryDelta to_odometry_proto(const Pose2& delta);
// The scan rules' odometry check (rules/scan_rules.h), as the SDK applies it.
Result<Pose2> from_proto(const v1::OdometryDelta& delta, const std::string& path);

// (x, y, theta) covariance, row-major, as PoseEstimate.covariance documents.
void to_proto(const PoseCovariance& covariance, google::protobuf::RepeatedField<double>* out);
// Needs 9 finite values, naming the field from `path` ("covariance[4] is NaN").
Result<PoseCovariance> from_proto(const google::protobuf::RepeatedField<double>& covariance,
                                  const std::string& path);

}  // namespace psoloc
