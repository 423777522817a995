#pragma once

// Accuracy metrics of the paper: per-pose absolute errors, the trap count and the
// quality function Q_e of Eq. (6) (Eq. (7) is the one-pose case).

#include <span>
#include <vector>

#include "core/geometry/pose2.h"

namespace psoloc {

struct PoseError {
  double dx_m = 0.0;        // |x - x_true|
  double dy_m = 0.0;        // |y - y_true|
  double dtheta_rad = 0.0;  // |theta - theta_true|, wrapped
  double translation_m() const;
};

PoseError pose_error(const Pose2& estimate, const Pose2& truth);

// A trapped estimate: off by more than the ALM margins (15 cm or 15 deg).
bool is_trapped(const PoseError& error, double max_translation_m = 0.15,
                double max_rotation_rad = 0.2617993877991494);

struct ErrorSummary {
  int count = 0;
  double mean_dx_cm = 0.0;
  double mean_dy_cm = 0.0;
  double mean_dtheta_deg = 0.0;
  double mean_translation_cm = 0.0;
  double max_translation_cm = 0.0;
  double max_dtheta_deg = 0.0;
  double mean_repeats = 0.0;
  int traps = 0;
  // Eq. (6): (mean |dx| [cm] + mean |dy| [cm] + mean |dw| [deg] + mean repeated) / 4.
  double quality_qe = 0.0;
};

// errors and repeats are per pose, same length.
ErrorSummary summarize_errors(std::span<const PoseError> errors, std::span<const int> repeats);

}  // namespace psoloc
