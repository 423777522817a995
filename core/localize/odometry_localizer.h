#pragma once

// OdometryLocalizer: dead reckoning from a given initial pose, the paper's
// odometrical baseline (Table 4). It composes the odometry deltas and never looks
// at the scan except to report the fitness of its pose.

#include <memory>

#include "core/distance/nearest_wall_distance.h"
#include "core/localize/localizer.h"
#include "core/localize/localizer_config.h"
#include "core/localize/odometry_motion_model.h"

namespace psoloc {

class OdometryLocalizer final : public Localizer {
 public:
  OdometryLocalizer(LocalizerConfig config, std::shared_ptr<const NearestWallDistance> distance);

  LocalizationResult process(const Scan& scan, const Pose2& odometry_delta) override;
  void reset() override;

 private:
  LocalizerConfig config_;
  std::shared_ptr<const NearestWallDistance> distance_;
  Pose2 pose_;
  PoseCovariance covariance_ = PoseCovariance::Zero();  // the initial pose is given
  bool first_scan_ = true;
};

}  // namespace psoloc
