#pragma once

// GlobalLocalizer: PSO-ALM global localization at building scale, then tracking.
//  - Acquisition: a global search (global_search.h) on the first scan and again
//    every search_every_scans scans (restarts). Its distinct minima join a set of
//    tracked hypotheses (hypothesis_set.h). Multi-hypothesis ALM: on every scan each
//    hypothesis is moved by the odometry and refined on the scan; the refined pose
//    is its match only if it passes the ALM check of section 2.3 against the
//    odometry (Algorithm 4's test, applied to every scan instead of one pair), else
//    the hypothesis stays where the odometry puts it, unmatched on that scan. Each
//    gathers evidence from how well it explains the scans, and goes when that
//    evidence falls drop_nats behind.
//    A newcomer is also scored on the recent scans it was not followed through
//    (moved back along the odometry: HypothesisSet::past_evidence()), so a place
//    that explains only the latest scan cannot join level with one that explained
//    them all.
//  - The fix: the best hypothesis becomes verified (kLocalized) only once it has
//    made several independent observations (observation_novelty.h: new views, not
//    repeats of one), is pinned down by the scans (on evidence_min_scans
//    consecutive scans, the one it was found on included, leading or not, and on
//    none of them out-fitted by another hypothesis by more than one observation
//    may count: contradicted()), has
//    outlived min_searches searches after the one that found it (run at once, on
//    the scan it is otherwise ready: independent chances to find a rival, not a
//    wait), leads every other by the dominance margin
//    (GlobalSearchConfig::dominance_nats, 1000:1), and is free-space consistent:
//    few of its beams cross a mapped wall before their end (free_space_check.h;
//    the fitness alone preferred places
//    20-32 m off among clutter on fr079), and is sure of its pose: its pose fused
//    over the scans it was followed through (pose_fusion.h: each scan match with
//    its covariance, carried by the odometry with config.mcl's odometry noise)
//    lies within the ALM margins at three sigma (precise()). The fix reports that
//    fused pose and covariance and hands the pose to the tracker: one scan's match
//    along a corridor it barely saw was 15.6 cm off at an 8 cm sigma (office,
//    Pepper +-5 %), the fused pose 3.4 cm at 1.8 cm. With two or more
//    hypotheses and no such lead: kAmbiguous with all of them, never a pick. A
//    symmetric building therefore stays ambiguous for as long as it looks the same.
//  - The robot cannot teleport: once a pose was LOCALIZED, a fix (after a lost or
//    downgraded track) outside that pose's slide region (moved by the odometry,
//    grown by the ALM margins per scan since: slide_region()) needs the scan to
//    rule the region out: a search of it finds no place whose beams stay clear of
//    mapped walls (teleports()). A poor fit rules nothing out: clutter the map
//    does not hold spoils the fit at the true pose (fr079, seed 2: no hypothesis
//    at the true place, a place 22 m away fixed after 3 m of odometry), but never
//    sends a beam through a wall.
//  - Tracking: the fix is handed to the tracker (PSO-ALM Algorithm 5 or, with
//    GlobalTracker::kMcl, the MCL baseline: the hybrid). kLost from the tracker
//    starts a new acquisition.
//  - Failure detection while tracking: the track stays in the hypothesis set, and a
//    cheap background search (background_*) adds the places that explain a scan at
//    least as well, behind the track by drop_nats. They are followed like acquisition
//    hypotheses; once the track no longer dominates, it is downgraded (kAmbiguous)
//    and acquisition goes on from the set as it stands.
//  - Probation: a track that was not LOCALIZED on alm.lost_after_unverified
//    consecutive scans (the ALM check failed, or the fit was worse than a fix's
//    max_fix_fitness_m) no longer verifies itself: its tracker's pair check compares
//    two poses of one window search with the odometry, which says nothing about the
//    place once the track has slid. Every search_every_scans scans a search covers
//    the poses it may have slid to since it was last verified (the ALM margins per
//    scan), and those rivals join the set level with it. The track is LOCALIZED
//    again only under the fix rule: dominant, a good fit, pinned down by the scans,
//    min_searches such searches since the probation began. A rival that takes the
//    lead downgrades it as above.
//  - A pose hint (set_pose_hint, AMCL's /initialpose) restarts acquisition with a
//    second search at every restart, seeded in the hint's region (pose_hint.h), next
//    to the whole-map one. The hint replaces the motion that disambiguates, never
//    the evidence: a hypothesis inside the hint's 99 % region is fixed without the
//    count of independent observations once it is the best of the whole set, leads
//    every other one inside the region by dominance_nats (evidence a robot at rest,
//    one view, does not gather: it is not verified, hint or not), has
//    evidence_min_scans scans, is pinned down by the scans as the ordinary fix must
//    be, has min_searches whole-map searches behind it and fits
//    (max_fix_fitness_m). A twin outside the region does
//    not block it (the operator's knowledge rules it out, as the hint does for
//    AMCL's particles); a place outside that explains the scans better does. A
//    wrong hint therefore gives no fix at all, and the ordinary rule still finds the
//    true place.

#include <deque>
#include <memory>
#include <optional>
#include <unordered_map>
#include <vector>

#include "core/common/random.h"
#include "core/common/result.h"
#include "core/fitness/fitness.h"
#include "core/localize/free_space_check.h"
#include "core/localize/global_search.h"
#include "core/localize/hypothesis_set.h"
#include "core/localize/localizer.h"
#include "core/localize/localizer_config.h"
#include "core/localize/observation_novelty.h"
#include "core/localize/pose_fusion.h"
#include "core/localize/pose_hint.h"
#include "core/localize/prepared_map.h"
#include "core/map/map.h"
#include "core/map/search_space.h"
#include "core/optimize/optimizer.h"

namespace psoloc {

class GlobalLocalizer final : public Localizer {
 public:
  // config.global must be enabled and valid; optimizer.kind PSO, GA or GEO (its
  // PSO coefficients drive the global swarm; the tracker uses the optimizer as is).
  // The prepared map is shared with the tracker (and the hybrid's MCL): one field.
  static Result<std::unique_ptr<GlobalLocalizer>> create(
      std::shared_ptr<const PreparedMap> prepared, const LocalizerConfig& config);

  LocalizationResult process(const Scan& scan, const Pose2& odometry_delta) override;
  void reset() override;
  Status set_pose_hint(const Pose2& pose, const PoseCovariance& covariance) override;

  // Skips acquisition: the next scan is tracked from this (verified) pose, e.g. a
  // known start pose for a tracking benchmark.
  void start_tracking(const Pose2& pose);

  // Why the latest scan was not a first fix: each fix condition (the class comment)
  // the best hypothesis failed after that scan. All false while tracking. For
  // diagnostics: the tests assert why a fix waits; a per-scan dump can print it.
  struct FixBlockers {
    bool no_hypothesis = false;  // nothing tracked
    bool not_dominant = false;   // the runner-up within dominance_nats
    bool observations = false;   // fewer than evidence_min_scans independent observations
    bool not_pinned = false;     // not pinned down on evidence_min_scans scans
    bool contradicted = false;   // a rival explains the latest scan better (contradicted())
    bool searches = false;       // fewer than min_searches searches survived
    bool fitness = false;        // fit above max_fix_fitness_m
    bool free_space = false;     // too many beams through mapped walls
    bool imprecise = false;      // its fused pose is not sure enough (precise())
    int pinned_scans = 0;        // the best's run of pinned scans
    bool teleport = false;       // ready, but outside the last verified pose's region (teleports())
  };
  FixBlockers fix_blockers() const;

  bool localized() const { return tracking_; }
  size_t hypothesis_count() const { return hypotheses_.size(); }
  const HypothesisSet& hypotheses() const { return hypotheses_; }

 private:
  GlobalLocalizer(std::shared_ptr<const PreparedMap> prepared, LocalizerConfig config,
                  std::unique_ptr<Optimizer> swarm, std::unique_ptr<Localizer> alm_tracker);

  // `novelty`: the scan's new information (observation_novelty.h).
  void acquire(const Scan& scan, const Pose2& delta, double novelty, LocalizationResult* result);
  // Failure detection on a tracked scan: follows the track and its rivals, runs the
  // background search when due, and downgrades `result` when the track is beaten.
  void watch(const Scan& scan, const Pose2& delta, double novelty, LocalizationResult* result);
  // Moves and re-fits every hypothesis except `track_id` (the tracker's own, placed
  // at `track`); one whose match fails the ALM check is carried by the odometry
  // (unmatched_).
  void update_hypotheses(const ScanFitness& fitness, const Pose2& delta, double novelty,
                         int64_t* evaluations, uint64_t track_id = 0, const Pose2& track = Pose2());
  GlobalSearchResult search(const Scan& scan, const ScanFitness& fitness, int seed_samples,
                            const PoseSampler& sampler = nullptr);
  // Probation's search: the poses the track may have slid to since it was last
  // verified, with the whole-map search's sample density.
  // The poses a pose may have slid to off the odometry in `scans` unverified scans
  // (the ALM margins per scan, from the tracker's window on), around `center`.
  struct SlideRegion {
    Pose2 center;
    double radius_m = 0.0;
    double half_turn_rad = 0.0;
    bool contains(const Pose2& pose) const;
  };
  SlideRegion slide_region(const Pose2& center, int scans) const;
  // A search of `region` with the whole-map search's sample density.
  GlobalSearchResult search_region(const Scan& scan, const ScanFitness& fitness,
                                   const SlideRegion& region);
  // True when fixing `candidate` would teleport the robot: it lies outside the
  // slide region of the last verified pose (moved by the odometry since), and a
  // search of that region finds a place there the scan does not contradict
  // (free_space_consistent()). Runs that search only for a candidate outside.
  bool teleports(const Scan& scan, const ScanFitness& fitness, const TrackedHypothesis& candidate,
                 int64_t* evaluations);
  // The hinted search of a restart, with the whole-map search's sample density.
  GlobalSearchResult search_hint(const Scan& scan, const ScanFitness& fitness);
  // A newcomer found on the latest scan (reached by `delta`), scored on the earlier
  // scans in history_: HypothesisSet::past_evidence().
  double past_evidence(const Hypothesis& newcomer, const Pose2& delta, int64_t* evaluations) const;
  // Keeps the latest scan's wall points (config.beams) for past_evidence(), with the
  // set's best fit on it.
  void remember(std::vector<Eigen::Vector2f> points, const Pose2& delta, double novelty);
  // Follows every hypothesis' fused pose (pose_fusion.h) to the latest scan: those
  // followed on the scan before are moved by `delta` and fused with their scan
  // match on `fitness` (null: no scan to check against, moved only); newcomers
  // start from their match. Runs once per hypothesis per scan however often called.
  void fuse_hypotheses(const ScanFitness* fitness, const Pose2& delta, double novelty);
  // False when hypothesis `id`'s match on the latest scan failed the ALM check and
  // it was carried by the odometry instead (update_hypotheses()).
  bool matched(uint64_t id) const;
  // The fused pose of hypothesis `id`, or nullptr.
  const FusedPose* fused_pose(uint64_t id) const;
  // `best`'s fused covariance puts its pose within the promise of a verified pose
  // with high confidence (the bound is derived in the .cc, in one place).
  bool precise(const TrackedHypothesis& best) const;
  // The best hypothesis when it meets every fix condition (the fix, above).
  const TrackedHypothesis* fix_candidate() const;
  // True when the best meets every fix condition but the searches it survived: its
  // confirming search runs at once.
  bool awaits_confirmation() const;
  // Every fix condition but the searches survived.
  bool ready_but_searches(const TrackedHypothesis& best) const;
  // At most max_fix_through_wall_share of the latest scan's beams cross a mapped
  // wall under `pose` (free_space_check.h).
  bool free_space_consistent(const Pose2& pose) const;
  // Three sigma of `covariance` (its longest position axis, and the heading) inside
  // the ALM margins: known as well as a fix must be (precise()).
  bool within_fix_margins(const PoseCovariance& covariance) const;
  // Whether `match` (the latest scan's match covariance at `pose`) leans on beams
  // that `pose` sends through a mapped wall (free_space_check.h): more than half of
  // what it knows in some direction comes from them, and the other beams alone do
  // not know the pose within_fix_margins().
  bool leans_on_unseen_walls(const ScanFitness& fitness, const Pose2& pose,
                             const PoseCovariance& match) const;
  // Counts the consecutive scans on which `best`'s pose is pinned down by the scan
  // (pinned_scans_; a new `best` starts a new run). Acquisition counts
  // best_for_pinning(), probation the dominant hypothesis.
  void count_pinned(const ScanFitness& fitness, const TrackedHypothesis* best);
  const TrackedHypothesis* best_for_pinning() const;
  // `best` is pinned_id_, its run has evidence_min_scans scans, and the latest scan
  // does not contradict it.
  bool pinned_down(const TrackedHypothesis& best) const;
  // The latest scan contradicts `best` (scan_agreement.h).
  bool contradicted(const TrackedHypothesis& best) const;
  // The fix the pose hint allows (see the class comment), or nullptr; without
  // count_searches, every condition but the searches survived.
  const TrackedHypothesis* hinted_fix_candidate(bool count_searches = true) const;
  void begin_watch(const Pose2& pose, double fitness_m);
  // Probation (see the class comment): counts the scans the track was not
  // LOCALIZED, starts the probation and holds the track's LOCALIZED back until it
  // meets the fix rule again.
  void judge_track(LocalizationResult* result);
  // Hands a verified pose of `scan` to the tracker, with its covariance when known.
  Status start_tracker(const Pose2& pose, const std::optional<PoseCovariance>& covariance,
                       const Scan& scan);
  // Builds the hybrid's MCL around `pose` and weighs `scan` with it.
  Status start_mcl(const Pose2& pose, const Scan& scan, LocalizationResult* result);

  std::shared_ptr<const PreparedMap> prepared_;
  LocalizerConfig config_;
  const NearestWallDistance* distance_;  // prepared_->distance
  const SearchSpace* space_;             // prepared_->space
  FreeSpaceCheck free_space_;            // for prepared_'s map and distance
  std::unique_ptr<Optimizer> swarm_;
  std::unique_ptr<Localizer> alm_tracker_;  // kAlm; built once, reset per fix
  std::unique_ptr<Localizer> mcl_tracker_;  // kMcl; built at each fix around it
  Localizer* tracker_ = nullptr;            // the active one while tracking_
  Rng rng_;

  bool tracking_ = false;
  bool first_scan_ = true;
  int scans_since_search_ = 0;
  HypothesisSet hypotheses_;
  ObservationNovelty novelty_;
  uint64_t track_id_ = 0;       // the tracker's hypothesis in hypotheses_ while tracking_
  int unverified_run_ = 0;      // consecutive tracked scans that were not LOCALIZED
  bool probation_ = false;      // judge_track()
  int probation_searches_ = 0;  // search_region() runs since the probation began
  int probation_scans_since_search_ = 0;
  int scans_since_verified_ = 0;  // tracked scans since the tracker's last LOCALIZED
  // Consecutive scans on which hypothesis pinned_id_ was the best (on probation: the
  // dominant one) and its scan covariance put its 3-sigma ellipse inside one basin
  // (separation_m, _rad).
  uint64_t pinned_id_ = 0;
  int pinned_scans_ = 0;
  std::optional<Pose2> pending_start_;  // start_tracking() with the MCL tracker
  std::optional<PoseHint> hint_;        // until the next fix or reset()
  // The latest LOCALIZED pose, moved by the odometry since, and the scans since it:
  // after a lost track the robot is in its slide region (teleports()). Kept until
  // reset() or a pose hint (the robot may have been carried).
  struct LastVerified {
    Pose2 pose;
    int scans = 0;
  };
  std::optional<LastVerified> last_verified_;
  bool teleport_blocked_ = false;  // the latest scan's fix was a teleport
  // The latest scans, newest last (at most hypotheses_.history_scans()).
  struct PastScan {
    std::vector<Eigen::Vector2f> points;  // robot frame, config.beams
    Pose2 delta;                          // odometry from the scan before to this one
    double best_fitness_m = 0.0;          // the set's best fit on it; NaN: none
    double novelty = 1.0;                 // its new information
  };
  std::deque<PastScan> history_;
  // Each hypothesis' pose fused over the scans it was followed through (what a fix
  // reports and hands to the tracker), by id; those of hypotheses that are gone
  // are dropped on the next scan (fuse_hypotheses()).
  struct FusedTrack {
    FusedPose fused;
    int64_t scan = 0;  // the scan it was last carried to (scan_count_)
  };
  std::unordered_map<uint64_t, FusedTrack> fused_;
  // The hypotheses whose match on the latest update_hypotheses() scan failed the
  // ALM check, by id: the consecutive scans each has been carried by the odometry
  // since a scan last matched it (neither fused nor pinned on those scans).
  std::unordered_map<uint64_t, int> unmatched_;
  int64_t scan_count_ = 0;      // scans processed since reset()
  std::vector<BeamRay> beams_;  // the latest scan's, config.beams
  // The latest scan's wall points from every beam (config.beams without its
  // subsampling), on which the set compares places point by point
  // (scan_evidence.h): a feature narrower than the subsample's beam step (a
  // chamfer 9 m away: a few of 271 beams, at most one of 60) would be invisible.
  ScanFitness every_beam_;
  // The same beams' that saw no wall within their usable range (select_free_rays()):
  // the set compares places on them too, after every_beam_'s points.
  std::vector<BeamRay> free_rays_;
  // What every_beam_ and free_rays_ give the set for a hypothesis: their residuals at
  // its pose (a free ray's: depth_behind_wall()); none
  // for the track (`track_id`: scored by the fit refined in its basin, not at its pose).
  HypothesisSet::Residuals residuals_except(uint64_t track_id) const;
};

}  // namespace psoloc
