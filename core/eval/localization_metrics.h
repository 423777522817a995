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

// How far an estimate may be from the truth and still be right: one definition
// for every bench and test that calls a pose wrong.
struct PoseTolerance {
  double translation_m;
  double rotation_rad;
};
// Against the simulator's exact truth: the ALM margins (15 cm, 15 deg), the
// paper's limit of a trapped estimate.
inline constexpr PoseTolerance kSimulationTolerance{0.15, 0.2617993877991494};
// Against a real log's reference (GMapping, itself a few cm off): 0.5 m, 10 deg.
inline constexpr PoseTolerance kReferenceTolerance{0.5, 0.17453292519943295};

bool within_tolerance(const PoseError& error, const PoseTolerance& tolerance);
bool within_tolerance(const Pose2& estimate, const Pose2& truth, const PoseTolerance& tolerance);

// A trapped estimate: outside the tolerance (the paper's: the ALM margins).
bool is_trapped(const PoseError& error, const PoseTolerance& tolerance = kSimulationTolerance);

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
