#pragma once

// GlobalLocalizer: PSO-ALM global localization at building scale, then tracking.
//  - Acquisition: a global search (global_search.h) on the first scan and again
//    every search_every_scans scans (restarts). Its distinct minima join a set of
//    tracked hypotheses. Multi-hypothesis ALM: on every scan each hypothesis is
//    moved by the odometry, refined on the scan, and kept only if the refined pose
//    passes the ALM check of section 2.3 against the odometry (Algorithm 4's test,
//    applied to every scan instead of one pair) and scores near the best.
//  - The fix: the best hypothesis becomes verified only once it is old, has moved,
//    has outlived several restarts and no other hypothesis explains the scans nearly
//    as well (GlobalSearchConfig). Until then: kUnverified with the best guess. A
//    symmetric building therefore stays unverified rather than picking a side.
//  - Tracking: the fix is handed to the tracker (PSO-ALM Algorithm 5 or, with
//    GlobalTracker::kMcl, the MCL baseline: the hybrid). kLost from the tracker
//    starts a new acquisition.

#include <memory>
#include <optional>
#include <vector>

#include "core/common/random.h"
#include "core/common/result.h"
#include "core/fitness/fitness.h"
#include "core/localize/hypotheses.h"
#include "core/localize/localizer.h"
#include "core/localize/localizer_config.h"
#include "core/map/map.h"
#include "core/map/search_space.h"
#include "core/optimize/optimizer.h"

namespace psoloc {

class GlobalLocalizer final : public Localizer {
 public:
  // config.global must be enabled and valid; optimizer.kind PSO, GA or GEO (its
  // PSO coefficients drive the global swarm; the tracker uses the optimizer as is).
  static Result<std::unique_ptr<GlobalLocalizer>> create(const Map& map,
                                                         const LocalizerConfig& config);

  LocalizationResult process(const Scan& scan, const Pose2& odometry_delta) override;
  void reset() override;

  // Skips acquisition: the next scan is tracked from this (verified) pose, e.g. a
  // known start pose for a tracking benchmark.
  void start_tracking(const Pose2& pose);

  bool localized() const { return tracking_; }
  size_t hypothesis_count() const { return hypotheses_.size(); }

 private:
  struct Tracked {
    Pose2 pose;
    double score_m = 0.0;  // EMA of the fitness, m
    int age_scans = 0;     // scans survived since it joined
    int searches_survived = 0;
    double travelled_m = 0.0;
    double rotated_rad = 0.0;
  };

  GlobalLocalizer(Map map, LocalizerConfig config, std::unique_ptr<NearestWallDistance> distance,
                  std::unique_ptr<SearchSpace> space, std::unique_ptr<Optimizer> swarm,
                  std::unique_ptr<Localizer> alm_tracker);

  void acquire(const Scan& scan, const Pose2& delta, LocalizationResult* result);
  void update_hypotheses(const ScanFitness& fitness, const Pose2& delta, int64_t* evaluations);
  void add_hypotheses(const std::vector<Hypothesis>& found);
  const Tracked* fix_candidate() const;
  // Hands a verified pose of `scan` to the tracker.
  Status start_tracker(const Pose2& pose, const Scan& scan);
  // Builds the hybrid's MCL around `pose` and weighs `scan` with it.
  Status start_mcl(const Pose2& pose, const Scan& scan, LocalizationResult* result);

  Map map_;
  LocalizerConfig config_;
  std::unique_ptr<NearestWallDistance> distance_;
  std::unique_ptr<SearchSpace> space_;
  std::unique_ptr<Optimizer> swarm_;
  std::unique_ptr<Localizer> alm_tracker_;  // kAlm; built once, reset per fix
  std::unique_ptr<Localizer> mcl_tracker_;  // kMcl; built at each fix around it
  Localizer* tracker_ = nullptr;            // the active one while tracking_
  Rng rng_;

  bool tracking_ = false;
  bool first_scan_ = true;
  int scans_since_search_ = 0;
  std::vector<Tracked> hypotheses_;
  std::optional<Pose2> pending_start_;  // start_tracking() with the MCL tracker
};

}  // namespace psoloc
