#pragma once

// Pose fusion: one place's pose from all the scans it was followed through, not
// the latest scan alone. Each scan match is a measurement of the pose with its
// Laplace covariance (pose_covariance.h); between scans the estimate is carried by
// the odometry with the odometry's noise (propagate_covariance). The fused pose is
// the information-weighted combination (a Kalman filter on SE(2), heading wrapped).
// Why: one scan's match along a poorly seen direction (a corridor seen by a few
// beams) can sit 3 sigma off, and the next scans that see nothing along it keep it
// there; the scans before it that did see that direction still know better.

#include "core/geometry/pose2.h"
#include "core/localize/localizer.h"
#include "core/localize/odometry_motion_model.h"

namespace psoloc {

struct FusedPose {
  Pose2 pose;                                              // map frame
  PoseCovariance covariance = PoseCovariance::Identity();  // m^2, m*rad, rad^2
  int measurements = 0;                                    // scans fused into it
};

// The estimate moved by the odometry `delta` (robot frame) with its noise added.
FusedPose predict_fused(const FusedPose& fused, const Pose2& delta, const OdometryNoise& noise);

// The squared Mahalanobis distance of a measurement from the estimate, under the
// sum of both covariances (3 degrees of freedom when both are right).
double innovation_nees(const FusedPose& fused, const Pose2& measured,
                       const PoseCovariance& measured_covariance);

// The estimate updated with one measurement of the pose (heading differences
// wrapped): information adds, the mean moves by the Kalman gain. A direction the
// measurement does not see (a huge variance there) leaves the estimate as it was.
FusedPose fuse_measurement(const FusedPose& prior, const Pose2& measured,
                           const PoseCovariance& measured_covariance);

}  // namespace psoloc
