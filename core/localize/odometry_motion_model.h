#pragma once

// Sampling from the differential-drive odometry motion model (Probabilistic
// Robotics Table 5.6), as nav2_amcl's DifferentialMotionModel does it: the motion is
// split into rot1, trans, rot2; each is perturbed by zero-mean noise whose variance
// is a weighted sum of the squared components, and the rotation noise of rot1 uses
// min(|rot1|, |pi - rot1|) so driving backwards is not a half-turn of noise.

#include "core/common/random.h"
#include "core/geometry/pose2.h"

namespace psoloc {

// The variance weights (nav2_amcl's defaults). MclConfig holds the configured ones:
// MCL, the odometry covariance and a fix's fused pose all use that one model.
struct OdometryNoise {
  double alpha1 = 0.2;  // rotation from rotation
  double alpha2 = 0.2;  // rotation from translation
  double alpha3 = 0.2;  // translation from translation
  double alpha4 = 0.2;  // translation from rotation

  bool operator==(const OdometryNoise&) const = default;
};

// The particle moved by a noisy version of `delta` (robot frame motion).
Pose2 sample_odometry_motion(const Pose2& particle, const Pose2& delta, const OdometryNoise& noise,
                             Rng& rng);

}  // namespace psoloc
