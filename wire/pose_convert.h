#pragma once

// Pose2 / OdometryDelta <-> core Pose2.

#include <string>

#include "core/common/result.h"
#include "core/geometry/pose2.h"
#include "psoloc/v1/types.pb.h"

namespace psoloc {

v1::Pose2 to_proto(const Pose2& pose);
// Rejects NaN / inf components, naming them from `path` ("map.grid.origin.x is NaN").
Result<Pose2> from_proto(const v1::Pose2& pose, const std::string& path);

v1::OdometryDelta to_odometry_proto(const Pose2& delta);
// The scan rules' odometry check (rules/scan_rules.h), as the SDK applies it.
Result<Pose2> from_proto(const v1::OdometryDelta& delta, const std::string& path);

}  // namespace psoloc
