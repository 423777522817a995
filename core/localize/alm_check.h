#pragma once

// The ALM integrity check (section 2.3): an estimate is accepted only when its
// motion from the previous estimate agrees with the odometry delta.

#include "core/geometry/pose2.h"
#include "core/localize/localizer_config.h"

namespace psoloc {

struct AlmCheckResult {
  bool passed = false;
  double translation_error_m = 0.0;  // delta p
  double rotation_error_rad = 0.0;   // delta omega
};

// `previous` and `current` are map-frame estimates; `odometry` is the measured motion
// from previous to current in the robot frame at `previous`. Both margins must hold.
// kSe2 compares previous^-1 * current with odometry as vectors in the earlier frame;
// kMagnitude is the paper's | |dp_a| - |dp_r| | and | |dw_a| - |dw_r| |.
AlmCheckResult check_motion(const Pose2& previous, const Pose2& current, const Pose2& odometry,
                            const AlmConfig& config);

}  // namespace psoloc
