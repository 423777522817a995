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
//  - TrackingConfig::continuous (building-scale logs): every scan after the fix gets
//    a pose from a windowed search around the last tracked pose * odometry, with a
//    motion prior; it is kLocalized only when it passes the check against the last
//    verified pose and the odometry accumulated since. Failures give kUnverified and
//    tracking goes on; see TrackingConfig for re-anchoring and kLost. With
//    alm.window_scans it must also agree with the odometry over that many scans
//    (alm_window.h): a track that slips by just under the margins on every scan
//    passes each one-step check.
// With ALM disabled every scan gets one plain run (the paper's vanilla baselines).

#include <memory>
#include <optional>
#include <vector>

#include "core/common/random.h"
#include "core/distance/nearest_wall_distance.h"
#include "core/fitness/fitness.h"
#include "core/localize/alm_window.h"
#include "core/localize/localizer.h"
#include "core/localize/localizer_config.h"
#include "core/localize/motion_prior.h"
#include "core/localize/odometry_noise_scale.h"
#include "core/localize/pose_search.h"
#include "core/map/search_space.h"
#include "core/optimize/optimizer.h"

namespace psoloc {

class AlmLocalizer final : public Localizer {
 public:
  AlmLocalizer(LocalizerConfig config, std::shared_ptr<const NearestWallDistance> distance,
               std::shared_ptr<const SearchSpace> space, std::unique_ptr<Optimizer> optimizer);

  LocalizationResult process(const Scan& scan, const Pose2& odometry_delta) override;
  void reset() override;
  // Hook for GlobalLocalizer: track from a pose verified elsewhere (Algorithm 5
  // from `pose`; the next scan's odometry delta moves on from it), with its
  // covariance when known (the motion prior's prediction starts from it).
  void start_tracking(const Pose2& pose,
                      const std::optional<PoseCovariance>& covariance = std::nullopt);

 private:
  struct Anchor {
    double timestamp_s = 0.0;
    std::vector<Eigen::Vector2f> points;
    Pose2 motion_since;  // odometry from the anchor scan to the latest scan
  };

  void process_plain(const ScanFitness& fitness, LocalizationResult* result);
  void process_initial(const ScanFitness& fitness, double timestamp_s, LocalizationResult* result);
  void process_tracking(const ScanFitness& fitness, LocalizationResult* result);
  void process_continuous(const ScanFitness& fitness, const Pose2& delta,
                          LocalizationResult* result);
  // Continuous tracking: result->covariance (and track_covariance_) for the track's
  // pose, moved on from `previous` by `delta`; `matched`: the pose is a scan match
  // with the motion prior (else dead reckoning).
  void track_covariance(const ScanFitness& fitness, const Pose2& previous, const Pose2& delta,
                        bool matched, LocalizationResult* result);
  // The tracking objective's motion prior around `prediction` (TrackingConfig).
  MotionPrior motion_prior(const Pose2& prediction) const;
  void accept_verified(const Hypothesis& h, const ScanFitness& fitness, LocalizationResult* result);
  void record(const PoseSearchResult& search, LocalizationResult* result) const;
  void count_unverified(LocalizationResult* result);
  bool enough_motion(const Pose2& motion) const;
  std::optional<SearchWindow> tracking_window(const Pose2& prediction) const;

  LocalizerConfig config_;
  std::shared_ptr<const NearestWallDistance> distance_;
  std::shared_ptr<const SearchSpace> space_;
  std::unique_ptr<Optimizer> optimizer_;
  PoseSearch search_;
  Rng rng_;

  bool localized_ = false;
  std::optional<Anchor> anchor_;
  Pose2 last_verified_;
  Pose2 motion_since_verified_;
  int consecutive_unverified_ = 0;
  bool first_scan_ = true;
  // Continuous tracking: the last reported pose, and whether last_verified_ is a
  // re-anchored (unverified) pose that must be confirmed like an Algorithm 4 pair.
  Pose2 track_;
  // The covariance of track_ (TrackedFit::pose_covariance), none when not known: the
  // motion prior's prediction is track_ * odometry with this moved along.
  std::optional<PoseCovariance> track_covariance_;
  // How much of mcl.odometry_noise this track's corrections show (the prediction's
  // noise in track_covariance_).
  OdometryNoiseScale odometry_scale_;
  bool reanchored_ = false;
  int reanchors_ = 0;  // re-anchors since the last verified pose
  // The track's poses of the last alm.window_scans scans (ALM over a window).
  AlmWindow window_;
};

}  // namespace psoloc
