#include "core/localize/odometry_localizer.h"

#include <chrono>

#include "core/fitness/fitness.h"
#include "core/localize/pose_covariance.h"
#include "core/scan/beam_selection.h"

namespace psoloc {

OdometryLocalizer::OdometryLocalizer(LocalizerConfig config,
                                     std::shared_ptr<const NearestWallDistance> distance)
    : config_(config), distance_(std::move(distance)), pose_(config_.initial_pose) {}

void OdometryLocalizer::reset() {
  pose_ = config_.initial_pose;
  covariance_ = PoseCovariance::Zero();
  first_scan_ = true;
}

LocalizationResult OdometryLocalizer::process(const Scan& scan, const Pose2& odometry_delta) {
  const auto start = std::chrono::steady_clock::now();
  if (!first_scan_) {
    // Dead reckoning: the uncertainty grows with every step (the MCL's motion noise).
    covariance_ =
        propagate_covariance(covariance_, pose_, odometry_delta, config_.mcl.odometry_noise);
    pose_ = pose_ * odometry_delta;
  }
  first_scan_ = false;

  ScanFitness fitness(*distance_, nullptr, config_.fitness);
  fitness.set_points(select_wall_points(scan, config_.beams));
  LocalizationResult result;
  // Nothing verifies dead reckoning; its estimate is the method's answer.
  result.status = LocalizationStatus::kLocalized;
  result.has_pose = true;
  result.pose = pose_;
  result.covariance = covariance_;
  result.fitness = fitness.evaluate(pose_);
  result.evaluations = 1;
  result.compute_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace psoloc
