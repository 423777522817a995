#pragma once

// MotionPrior: the odometry prediction as a soft term of the tracking objective.
// Along a corridor Eq. (3) is nearly flat, and a windowed search slides along it
// by tens of centimetres a scan (Intel, scans 13299-13302: 0.3 m in 3 scans, then
// the ALM check fails). The prior lets the odometry decide where the scan cannot:
// J(p) = Eq. (3) + weight_m * ((|t(p) - t(pred)| / sigma_m)^2 + (dtheta / sigma_rad)^2).
// Where the walls constrain the pose, Eq. (3) rises much faster than the prior.

#include "core/geometry/pose2.h"

namespace psoloc {

struct MotionPrior {
  Pose2 prediction;         // map frame: last tracked pose * odometry
  double weight_m = 0.0;    // fitness added at one sigma (m, the unit of Eq. 3); 0 = off
  double sigma_m = 0.05;    // translation scale, m
  double sigma_rad = 0.05;  // heading scale, rad

  double penalty(const Pose2& pose) const {
    if (weight_m <= 0.0) return 0.0;
    const double dt = std::hypot(pose.x - prediction.x, pose.y - prediction.y) / sigma_m;
    const double dr = angle_diff(pose.theta, prediction.theta) / sigma_rad;
    return weight_m * (dt * dt + dr * dr);
  }
};

}  // namespace psoloc
