#pragma once

// AlmLocalizer: global localization with an optimizer (PSO, GA or GEO) guarded by
// the ALM integrity check of section 2.3.
//  - No verified pose yet: keep the first scan as an anchor and accumulate odometry
//    until the motion is enough to form a pair, then Algorithm 4: optimize both
//    scans, accept when their relative motion agrees with the odometry, else
//    disperse and rerun (capped).
//  - Verified: Algorithm 5 for each later scan: one run, checked against the last
//    verified pose composed with the odometry since.
//  - `lost_after_unverified` consecutive failures: kLost, restart from Algorithm 4
//    (kidnapped-robot recovery).
// With ALM disabled every scan gets one plain run (the paper's vanilla baselines).

#include <memory>
#include <optional>
#include <vector>

#include "core/common/random.h"
#include "core/distance/nearest_wall_distance.h"
#include "core/fitness/fitness.h"
#include "core/localize/localizer.h"
#include "core/localize/localizer_config.h"
#include "core/localize/pose_search.h"
#include "core/map/search_space.h"
#include "core/optimize/optimizer.h"

namespace psoloc {

class AlmLocalizer final : public Localizer {
 public:
  AlmLocalizer(LocalizerConfig config, std::unique_ptr<NearestWallDistance> distance,
               std::unique_ptr<SearchSpace> space, std::unique_ptr<Optimizer> optimizer);

  LocalizationResult process(const Scan& scan, const Pose2& odometry_delta) override;
  void reset() override;

 private:
  struct Anchor {
    double timestamp_s = 0.0;
    std::vector<Eigen::Vector2f> points;
    Pose2 motion_since;  // odometry from the anchor scan to the latest scan
  };

  void process_plain(const ScanFitness& fitness, LocalizationResult* result);
  void process_initial(const ScanFitness& fitness, double timestamp_s, LocalizationResult* result);
  void process_tracking(const ScanFitness& fitness, LocalizationResult* result);
  void record(const PoseSearchResult& search, LocalizationResult* result) const;
  void count_unverified(LocalizationResult* result);
  bool enough_motion(const Pose2& motion) const;
  std::optional<SearchWindow> tracking_window(const Pose2& prediction) const;

  LocalizerConfig config_;
  std::unique_ptr<NearestWallDistance> distance_;
  std::unique_ptr<SearchSpace> space_;
  std::unique_ptr<Optimizer> optimizer_;
  PoseSearch search_;
  Rng rng_;

  bool localized_ = false;
  std::optional<Anchor> anchor_;
  Pose2 last_verified_;
  Pose2 motion_since_verified_;
  int consecutive_unverified_ = 0;
  bool first_scan_ = true;
};

}  // namespace psoloc
