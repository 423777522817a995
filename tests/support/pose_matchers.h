#pragma once

// PoseNear(expected, tol_m, tol_rad): gmock matcher on psoloc::Pose2.

#include <gmock/gmock.h>

#include <cmath>

#include "core/geometry/angle.h"
#include "core/geometry/pose2.h"

namespace psoloc::testing {

MATCHER_P3(PoseNear, expected, tolerance_m, tolerance_rad,
           "is within " + ::testing::PrintToString(tolerance_m) + " m and " +
               ::testing::PrintToString(tolerance_rad) + " rad of (" +
               ::testing::PrintToString(expected.x) + ", " + ::testing::PrintToString(expected.y) +
               ", " + ::testing::PrintToString(expected.theta) + ")") {
  const double dp = std::hypot(arg.x - expected.x, arg.y - expected.y);
  const double dw = std::abs(angle_diff(arg.theta, expected.theta));
  *result_listener << "pose (" << arg.x << ", " << arg.y << ", " << arg.theta << "), off by " << dp
                   << " m, " << dw << " rad";
  return dp <= tolerance_m && dw <= tolerance_rad;
}

}  // namespace psoloc::testing
