#pragma once

// Odometry error model for the simulator: wheel slip (random, proportional to the
// motion) and drift (systematic: a rotation bias per metre and a scale error).
// Dead reckoning then degrades along a path the way the paper's Table 4 shows for
// Pepper's built-in odometry (several cm and up to ~18 deg after M1..M7).

#include "core/common/random.h"
#include "core/geometry/pose2.h"

namespace psoloc {

struct OdometryNoiseParams {
  bool slip = false;   // random slip on
  bool drift = false;  // systematic drift on
  // Slip, 1-sigma, proportional: translation error per metre travelled (m/m) and
  // rotation error per radian turned (rad/rad); plus rotation error per metre (rad/m).
  double slip_translation_per_m = 0.02;
  double slip_rotation_per_rad = 0.03;
  double slip_rotation_per_m = 0.01;
  // Drift: heading bias per metre travelled (rad/m; 1 deg/m), translation scale
  // error (fraction; +0.01 = odometry reports 1 % more distance than driven) and
  // rotation scale error (fraction of each turn). With slip, M1..M7 (6.6 m, 330 deg
  // of turns) ends about 21 cm and 13 deg off on average (seeds 0..999); Table 4
  // has |dx| 17 cm, |dy| 10 cm (20 cm together) and 18.4 deg at M7.
  double drift_rotation_rad_per_m = 0.01745;
  double drift_translation_scale = 0.01;
  double drift_rotation_scale = 0.02;
};

// The odometry's report of the true relative motion `true_delta` (robot frame),
// via the rot1-trans-rot2 decomposition of the motion. Identity in, identity out
// when slip and drift are both off. Draws from `rng` only when slip is on.
Pose2 noisy_odometry_delta(const Pose2& true_delta, const OdometryNoiseParams& params, Rng& rng);

}  // namespace psoloc
