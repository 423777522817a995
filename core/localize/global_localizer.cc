#include "core/localize/global_localizer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "core/config/config_validation.h"
#include "core/geometry/angle.h"
#include "core/localize/alm_check.h"
#include "core/localize/alm_localizer.h"
#include "core/localize/free_space_check.h"
#include "core/localize/local_refinement.h"
#include "core/localize/make_localizer.h"
#include "core/localize/monte_carlo_localizer.h"
#include "core/localize/pose_covariance.h"
#include "core/localize/scan_agreement.h"
#include "core/scan/beam_selection.h"

namespace psoloc {
namespace {

// The ALM margins over `steps` odometry steps with no match between: each step may
// add one step's margins (as slide_region() grows the region).
AlmConfig margins_over(const AlmConfig& alm, int steps) {
  AlmConfig margins = alm;
  margins.max_translation_error_m *= steps;
  margins.max_rotation_error_rad *= steps;
  return margins;
}

LocalizerConfig tracker_config(const LocalizerConfig& config) {
  LocalizerConfig tracker = config;
  tracker.global.enabled = false;
  return tracker;
}

}  // namespace

Result<std::unique_ptr<GlobalLocalizer>> GlobalLocalizer::create(
    std::shared_ptr<const PreparedMap> prepared, const LocalizerConfig& config) {
  if (Status s = validate(config); !s.ok()) return make_error("config: " + s.error());
  if (!config.global.enabled) return make_error("config: global.enabled is false");
  const OptimizerKind kind = config.optimizer.kind;
  if (kind != OptimizerKind::kPso && kind != OptimizerKind::kGa && kind != OptimizerKind::kGeo) {
    return make_error("config: optimizer.kind is " + to_string(kind) +
                      ", global search needs pso, ga or geo");
  }
  if (prepared == nullptr) return make_error("map: not prepared");
  if (!same_distance_structure(prepared->distance_config, config.distance)) {
    return make_error("map: prepared with other distance settings than config.distance");
  }
  auto swarm = make_global_optimizer(config.optimizer, config.global, *prepared->space);
  if (!swarm.ok()) return make_error("config: " + swarm.error());
  std::unique_ptr<Localizer> alm;
  if (config.global.tracker == GlobalTracker::kAlm) {
    // On the same prepared map: the tracker reads this field (it used to build its own).
    auto made = make_localizer(prepared, tracker_config(config));
    if (!made.ok()) return make_error(made.error());
    alm = std::move(made).value();
    if (dynamic_cast<AlmLocalizer*>(alm.get()) == nullptr) {
      return make_error(
          "config: global.tracker alm needs an ALM localizer (optimizer pso, ga, geo)");
    }
  }
  return std::unique_ptr<GlobalLocalizer>(
      new GlobalLocalizer(std::move(prepared), config, std::move(swarm).value(), std::move(alm)));
}

GlobalLocalizer::GlobalLocalizer(std::shared_ptr<const PreparedMap> prepared,
                                 LocalizerConfig config, std::unique_ptr<Optimizer> swarm,
                                 std::unique_ptr<Localizer> alm_tracker)
    : prepared_(std::move(prepared)),
      config_(config),
      distance_(prepared_->distance.get()),
      space_(prepared_->space.get()),
      free_space_(free_space_check_for(prepared_->map, prepared_->distance_config)),
      swarm_(std::move(swarm)),
      alm_tracker_(std::move(alm_tracker)),
      rng_(config_.seed),
      hypotheses_(config_.global),
      novelty_(config_.global.novelty_cell_m, hypotheses_.history_scans()),
      every_beam_(*distance_, space_, config_.fitness) {}

void GlobalLocalizer::reset() {
  rng_ = Rng(config_.seed);
  tracking_ = false;
  first_scan_ = true;
  scans_since_search_ = 0;
  hypotheses_.clear();
  novelty_.reset();
  pinned_id_ = 0;
  pinned_scans_ = 0;
  track_id_ = 0;
  pending_start_.reset();
  hint_.reset();
  last_verified_.reset();
  teleport_blocked_ = false;
  history_.clear();
  fused_.clear();
  unmatched_.clear();
  scan_count_ = 0;
  unverified_run_ = 0;
  scans_since_verified_ = 0;
  probation_ = false;
  tracker_ = nullptr;
  mcl_tracker_.reset();
  if (alm_tracker_) alm_tracker_->reset();
}

Status GlobalLocalizer::set_pose_hint(const Pose2& pose, const PoseCovariance& covariance) {
  Result<PoseHint> hint = PoseHint::create(pose, covariance, *space_);
  if (!hint.ok()) return make_error(hint.error());
  // The robot may have been carried: the old pose, hypotheses and scan history go.
  reset();
  hint_ = std::move(hint).value();
  return Status::Ok();
}

void GlobalLocalizer::start_tracking(const Pose2& pose) {
  reset();
  first_scan_ = false;  // the next scan's odometry delta moves on from `pose`
  if (config_.global.tracker == GlobalTracker::kAlm) {
    static_cast<AlmLocalizer*>(alm_tracker_.get())->start_tracking(pose);
    tracker_ = alm_tracker_.get();
  } else {
    // Built lazily by the next process(), which then moves the pose by its delta.
    pending_start_ = pose;
  }
  tracking_ = true;
  begin_watch(pose, 0.0);
}

HypothesisSet::Residuals GlobalLocalizer::residuals_except(uint64_t track_id) const {
  return [this, track_id](const TrackedHypothesis& h) {
    if (h.id != 0 && h.id == track_id) return std::vector<float>();
    std::vector<float> residuals = every_beam_.residuals(h.pose);
    // A free ray is as far off as the map's wall on it lies short of its end,
    // truncated as the wall points are.
    const double truncate_m = every_beam_.config().truncate_m;
    residuals.reserve(residuals.size() + free_rays_.size());
    for (const BeamRay& ray : free_rays_) {
      const double depth = depth_behind_wall(ray, h.pose, *distance_, free_space_);
      residuals.push_back(
          static_cast<float>(truncate_m > 0.0 ? std::min(depth, truncate_m) : depth));
    }
    return residuals;
  };
}

void GlobalLocalizer::begin_watch(const Pose2& pose, double fitness_m) {
  hypotheses_.clear();
  fused_.clear();
  unverified_run_ = 0;
  scans_since_verified_ = 0;
  probation_ = false;
  pinned_scans_ = 0;  // a later acquisition counts afresh
  scans_since_search_ = 0;
  const std::vector<uint64_t> ids = hypotheses_.add({Hypothesis{pose, fitness_m}});
  track_id_ = ids.empty() ? 0 : ids.front();
}

LocalizationResult GlobalLocalizer::process(const Scan& scan, const Pose2& odometry_delta) {
  const auto start = std::chrono::steady_clock::now();
  const bool first = first_scan_;
  // A known start pose (amcl's initial pose) skips acquisition, as in AlmLocalizer.
  if (first && config_.tracking.start_from_initial_pose && !hint_) {
    start_tracking(config_.initial_pose);
  }
  const Pose2 delta = first ? Pose2() : odometry_delta;
  first_scan_ = false;
  ++scan_count_;
  teleport_blocked_ = false;
  if (last_verified_) {
    last_verified_->pose = last_verified_->pose * delta;
    ++last_verified_->scans;
  }
  // Every scan moves the novelty's odometry frame, tracked or not.
  beams_ = select_beams(scan, config_.beams);
  std::vector<Eigen::Vector2f> points = select_wall_points(scan, config_.beams);
  BeamSelection every_beam = config_.beams;
  every_beam.max_beams_per_laser = 0;
  every_beam_.set_points(select_wall_points(scan, every_beam));
  free_rays_ = select_free_rays(scan, every_beam);
  std::vector<float> point_ranges;
  point_ranges.reserve(every_beam_.points().size() + free_rays_.size());
  for (const Eigen::Vector2f& p : every_beam_.points()) point_ranges.push_back(p.norm());
  for (const BeamRay& ray : free_rays_) point_ranges.push_back((ray.end - ray.origin).norm());
  hypotheses_.set_point_ranges(std::move(point_ranges), every_beam_.points().size());
  const double novelty = novelty_.observe(points, delta);
  LocalizationResult result;
  if (tracking_ && tracker_ == nullptr && pending_start_) {
    // Hybrid after start_tracking(): the MCL starts around the moved known pose.
    if (Status s = start_mcl(*pending_start_ * delta, scan, &result); !s.ok()) {
      tracking_ = false;
    }
    pending_start_.reset();
  } else if (tracking_) {
    result = tracker_->process(scan, delta);
    if (result.status == LocalizationStatus::kLost) {
      // The tracker gave up (Algorithm 4's kidnapped-robot case): search again.
      tracking_ = false;
      tracker_ = nullptr;
      hypotheses_.clear();
      track_id_ = 0;
      scans_since_search_ = 0;
      probation_ = false;
    } else {
      watch(scan, delta, novelty, &result);
      // A verified pose explains its scan at least as well as a fix had to
      // (max_fix_fitness_m). A track that stops doing so is followed on, but is no
      // promise until it does again: fr079, the default verified episodes of tens
      // of scans 0.5-1.2 m and up to 32 deg off at fits of 0.15-0.27 m, where Intel
      // and ACES tracks stay below 0.15 on 99.9 % of scans.
      if (tracking_ && result.status == LocalizationStatus::kLocalized &&
          result.fitness > config_.global.max_fix_fitness_m) {
        result.status = LocalizationStatus::kUnverified;
      }
      if (tracking_) judge_track(&result);
    }
  } else {
    acquire(scan, delta, novelty, &result);
    // The trackers attach their own; acquisition's poses are scan matches, but a
    // fix's is fused over its scans (acquire() sets it) and stays.
    ScanFitness fitness(*distance_, space_, config_.fitness);
    fitness.set_points(select_wall_points(scan, config_.beams));
    attach_scan_covariance(fitness, &result);
  }
  remember(std::move(points), delta, novelty);
  if (result.status == LocalizationStatus::kLocalized)
    last_verified_ = LastVerified{result.pose, 0};
  result.compute_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return result;
}

GlobalSearchResult GlobalLocalizer::search(const Scan& scan, const ScanFitness& fitness,
                                           int seed_samples, const PoseSampler& sampler) {
  const GlobalSearchConfig& global = config_.global;
  FitnessConfig search_config = config_.fitness;
  search_config.truncate_m = global.search_truncate_m;
  ScanFitness search_fitness(*distance_, space_, search_config);
  BeamSelection beams = config_.beams;
  beams.max_beams_per_laser = global.beams;
  search_fitness.set_points(select_wall_points(scan, beams));
  GlobalSearchConfig sized = global;
  sized.seed_samples = seed_samples;
  sized.seeds = std::min(global.seeds, seed_samples);
  return global_search(search_fitness, fitness, *space_, *swarm_, sized, rng_.derive_seed(),
                       sampler);
}

GlobalSearchResult GlobalLocalizer::search_hint(const Scan& scan, const ScanFitness& fitness) {
  const GlobalSearchConfig& global = config_.global;
  const double share = hint_->area_m2() / std::max(space_->area_m2(), 1e-9);
  const int samples =
      std::clamp(static_cast<int>(std::lround(global.seed_samples * std::min(share, 1.0))),
                 std::min(global.seeds, global.seed_samples), global.seed_samples);
  const PoseHint hint = *hint_;
  return search(scan, fitness, samples, [hint](Rng& rng) { return hint.sample(rng); });
}

GlobalLocalizer::SlideRegion GlobalLocalizer::slide_region(const Pose2& center, int scans) const {
  // On each scan that was not verified the pose may have moved off the odometry by
  // up to the ALM margins (section 2.3), so the region grows by them per scan, from
  // the tracker's own window on. fr079: 25 misfit scans, 0.4 m and 27 deg, far inside it.
  const double n = static_cast<double>(scans);
  SlideRegion region;
  region.center = center;
  region.radius_m = std::max(config_.tracking.window_m, config_.alm.max_translation_error_m * n);
  region.half_turn_rad =
      std::min(kPi, std::max(config_.tracking.window_rad, config_.alm.max_rotation_error_rad * n));
  return region;
}

bool GlobalLocalizer::SlideRegion::contains(const Pose2& pose) const {
  return std::hypot(pose.x - center.x, pose.y - center.y) <= radius_m &&
         std::abs(normalize_angle(pose.theta - center.theta)) <= half_turn_rad;
}

GlobalSearchResult GlobalLocalizer::search_region(const Scan& scan, const ScanFitness& fitness,
                                                  const SlideRegion& region) {
  const GlobalSearchConfig& global = config_.global;
  // The disc times the share of headings, against the whole search space.
  const double volume = kPi * region.radius_m * region.radius_m * (region.half_turn_rad / kPi);
  const double share = volume / std::max(space_->area_m2(), 1e-9);
  const int samples =
      std::clamp(static_cast<int>(std::lround(global.seed_samples * std::min(share, 1.0))),
                 std::min(global.seeds, global.seed_samples), global.seed_samples);
  return search(scan, fitness, samples, [region](Rng& rng) {
    // Uniform over the disc and the heading interval.
    const double r = region.radius_m * std::sqrt(rng.uniform());
    const double a = rng.uniform(-kPi, kPi);
    return Pose2(region.center.x + r * std::cos(a), region.center.y + r * std::sin(a),
                 normalize_angle(region.center.theta +
                                 rng.uniform(-region.half_turn_rad, region.half_turn_rad)));
  });
}

bool GlobalLocalizer::teleports(const Scan& scan, const ScanFitness& fitness,
                                const TrackedHypothesis& candidate, int64_t* evaluations) {
  if (!last_verified_) return false;
  const SlideRegion region = slide_region(last_verified_->pose, last_verified_->scans);
  if (region.contains(candidate.pose)) return false;
  // Outside: the region is ruled out only when the scan contradicts every place in
  // it that explains it best (its beams cross mapped walls). Failing to fit is no
  // such verdict: clutter the map does not hold shortens beams and spoils the fit
  // at the true pose, it never sends a beam through a wall.
  const GlobalSearchResult found = search_region(scan, fitness, region);
  *evaluations += found.evaluations;
  return std::any_of(found.hypotheses.begin(), found.hypotheses.end(), [&](const Hypothesis& h) {
    return region.contains(h.pose) && free_space_consistent(h.pose);
  });
}

double GlobalLocalizer::past_evidence(const Hypothesis& newcomer, const Pose2& delta,
                                      int64_t* evaluations) const {
  const GlobalSearchConfig& global = config_.global;
  RefinementConfig refinement;
  refinement.iterations = global.refine_iterations;
  refinement.initial_step_m = 0.05;
  refinement.initial_step_rad = 0.02;
  std::vector<HypothesisSet::PastFit> fits;
  fits.reserve(history_.size());
  ScanFitness fitness(*distance_, space_, config_.fitness);
  // Followed backwards like a tracked hypothesis forwards: moved by the odometry,
  // refined in its basin (real odometry drifts), ALM-checked against the latest
  // pose a scan matched (`anchor`; the newcomer's own at first).
  Pose2 anchor = newcomer.pose;
  Pose2 to_anchor;     // odometry from the scan weighed to the anchor's scan
  int unmatched = 0;   // odometry steps from the scan weighed to the anchor's
  Pose2 step = delta;  // odometry from the scan before to the next later one
  double evidence = 0.0;
  for (auto it = history_.rbegin(); it != history_.rend(); ++it) {
    to_anchor = step * to_anchor;
    ++unmatched;
    const Pose2 predicted = anchor * to_anchor.inverse();
    step = it->delta;
    if (it->points.size() < kMinWallPoints || !std::isfinite(it->best_fitness_m)) {
      fits.push_back({0.0, std::numeric_limits<double>::quiet_NaN(), it->novelty});
      continue;
    }
    fitness.set_points(it->points);
    const Hypothesis at_prediction{predicted, fitness.evaluate(predicted)};
    ++*evaluations;
    const Hypothesis refined = refine_pose(fitness, at_prediction, refinement, evaluations);
    // A refinement that slides off the odometry (along a featureless corridor) says
    // nothing against the place: it is judged where the odometry puts it. Scoring
    // such a scan as unexplained rejected the true place's return after it had
    // vanished once, and left a lone wrong survivor to be fixed (door corridor,
    // Pepper +-5 %: 12 wrong verified poses in one of 20 runs).
    // The ALM margins bound the odometry's error over one step; over n steps from
    // the anchor the pose may be n margins off it (as slide_region() grows). Checked
    // step by step against the unmatched prediction, a newcomer found 17 cm off the
    // truth (its scan's noise minimum) kept that offset on every earlier scan, each
    // match there was "inconsistent" with it, it was judged 17 cm off on all of
    // them and joined 10 nats behind its half-turn twin, which was fixed 18-20 m off
    // (door corridor, single 270 deg laser, +-5 %, run seeds 8000033 and 8000035).
    const bool consistent =
        check_motion(refined.pose, anchor, to_anchor, margins_over(config_.alm, unmatched)).passed;
    const Hypothesis& h = consistent ? refined : at_prediction;
    if (consistent) {
      anchor = refined.pose;
      to_anchor = Pose2();
      unmatched = 0;
    }
    fits.push_back({h.fitness, it->best_fitness_m, it->novelty});
    evidence = hypotheses_.past_evidence(fits);
    // Too far behind to join already: the rest cannot bring it back (<= 0 each).
    if (evidence < -global.drop_nats) break;
  }
  return evidence;
}

void GlobalLocalizer::remember(std::vector<Eigen::Vector2f> points, const Pose2& delta,
                               double novelty) {
  const size_t capacity = hypotheses_.history_scans();
  if (capacity == 0) return;
  double best = std::numeric_limits<double>::infinity();
  for (const TrackedHypothesis& h : hypotheses_.hypotheses()) best = std::min(best, h.fitness_m);
  if (!std::isfinite(best)) best = std::numeric_limits<double>::quiet_NaN();
  history_.push_back({std::move(points), delta, best, novelty});
  while (history_.size() > capacity) history_.pop_front();
}

void GlobalLocalizer::acquire(const Scan& scan, const Pose2& delta, double novelty,
                              LocalizationResult* result) {
  const GlobalSearchConfig& global = config_.global;
  ScanFitness fitness(*distance_, space_, config_.fitness);
  fitness.set_points(select_wall_points(scan, config_.beams));
  if (hint_) hint_->move(delta);
  if (fitness.point_count() < kMinWallPoints) {
    hypotheses_.move(delta);  // nothing to check against
    fuse_hypotheses(nullptr, delta, novelty);
  } else {
    update_hypotheses(fitness, delta, novelty, &result->evaluations);
    fuse_hypotheses(&fitness, delta, novelty);
    count_pinned(fitness, best_for_pinning());
    // A restart every search_every_scans scans, and at once when nothing is tracked.
    const bool scheduled = ++scans_since_search_ >= global.search_every_scans;
    // A candidate that is ready but for the searches gets them at once, on this
    // scan: each search is an independent chance (its own seed) to find a rival the
    // others missed, and a scan later it would have no more chance, only a later
    // fix. Every search it survives without a rival taking the lead is one more
    // agreeing search, up to min_searches; a rival that joins close ends the run.
    int searches = 0;
    while (hypotheses_.empty() || (searches == 0 && scheduled) ||
           (searches < global.min_searches && awaits_confirmation())) {
      const GlobalSearchResult found = search(scan, fitness, global.seed_samples);
      result->evaluations += found.evaluations;
      hypotheses_.count_search();
      hypotheses_.add(
          found.hypotheses, 0.0,
          [&](const Hypothesis& h) { return past_evidence(h, delta, &result->evaluations); },
          residuals_except(track_id_));
      if (hint_) {
        const GlobalSearchResult hinted = search_hint(scan, fitness);
        result->evaluations += hinted.evaluations;
        hypotheses_.add(
            hinted.hypotheses, 0.0,
            [&](const Hypothesis& h) { return past_evidence(h, delta, &result->evaluations); },
            residuals_except(track_id_));
      }
      fuse_hypotheses(&fitness, delta, novelty);  // the newcomers start from this scan
      scans_since_search_ = 0;
      ++searches;
      // The scan a place is found on pins it as much as the next one: a new best
      // is counted on it (the one counted above already was).
      const TrackedHypothesis* best = best_for_pinning();
      if (best != nullptr && best->id != pinned_id_) count_pinned(fitness, best);
      if (hypotheses_.empty()) break;  // the search found nothing: next scan
    }
  }
  result->hypotheses = hypotheses_.report();
  const TrackedHypothesis* fix = fix_candidate();
  // The robot cannot teleport: a re-fix outside where the odometry puts the last
  // verified pose needs the scan to rule that region out (teleports()).
  teleport_blocked_ = fix != nullptr && teleports(scan, fitness, *fix, &result->evaluations);
  if (teleport_blocked_) fix = nullptr;
  if (fix == nullptr) fix = hinted_fix_candidate();
  if (fix != nullptr) {
    // The fix reports (and hands the tracker) the place's pose fused over its scans,
    // with that covariance: not the latest scan's match alone (pose_fusion.h).
    const FusedPose* fused = fused_pose(fix->id);
    const Pose2 pose = fused != nullptr ? fused->pose : fix->pose;
    const std::optional<PoseCovariance> covariance =
        fused != nullptr ? std::optional<PoseCovariance>(fused->covariance) : std::nullopt;
    const double fit = fitness.evaluate(pose);
    if (Status s = start_tracker(pose, covariance, scan); !s.ok()) {
      result->status = LocalizationStatus::kUnverified;
      result->has_pose = true;
      result->pose = pose;
      result->fitness = fit;
      return;
    }
    begin_watch(pose, fit);
    hint_.reset();  // used up: a later loss searches the whole map again
    result->status = LocalizationStatus::kLocalized;
    result->has_pose = true;
    result->pose = pose;
    result->fitness = fit;
    result->covariance = covariance;
    result->hypotheses = hypotheses_.report();
    return;
  }
  if (hypotheses_.empty()) {
    result->status = LocalizationStatus::kNeedMoreData;
    return;
  }
  // Several places and none dominant: say so. One place not yet proven: a guess.
  result->status =
      hypotheses_.size() >= 2 ? LocalizationStatus::kAmbiguous : LocalizationStatus::kUnverified;
  result->has_pose = true;
  result->pose = hypotheses_.hypotheses().front().pose;
  result->fitness = hypotheses_.hypotheses().front().fitness_m;
}

void GlobalLocalizer::watch(const Scan& scan, const Pose2& delta, double novelty,
                            LocalizationResult* result) {
  const GlobalSearchConfig& global = config_.global;
  if (global.background_seed_samples <= 0 || !result->has_pose) return;
  ScanFitness fitness(*distance_, space_, config_.fitness);
  fitness.set_points(select_wall_points(scan, config_.beams));
  if (fitness.point_count() < kMinWallPoints) {
    hypotheses_.move(delta);
    return;
  }
  if (hypotheses_.find(track_id_) == nullptr) begin_watch(result->pose, result->fitness);
  update_hypotheses(fitness, delta, novelty, &result->evaluations, track_id_, result->pose);
  if (probation_) {
    // On probation (judge_track()) the track competes with every pose it may have
    // slid to since it was last verified, and those rivals join level with it.
    count_pinned(fitness, hypotheses_.dominant());
    if (++probation_scans_since_search_ >= global.search_every_scans) {
      const GlobalSearchResult found =
          search_region(scan, fitness, slide_region(result->pose, scans_since_verified_));
      result->evaluations += found.evaluations;
      ++probation_searches_;
      // Judged from this scan on, without past_evidence(): the earlier scans' best
      // fits are the failed track's own. With it, fr079's window at scan 874 lost a
      // track that had stopped following the robot (it moved 2.3 m near scan 1405,
      // the track 0.3 m) without a rival at the true place ever leading, and then
      // fixed a place 32 m away (33 wrong poses); without it, 0 (before_after.md).
      hypotheses_.add(found.hypotheses, 0.0, nullptr, residuals_except(track_id_));
      probation_scans_since_search_ = 0;
    }
  }
  if (++scans_since_search_ >= global.background_search_every_scans) {
    const GlobalSearchResult found = search(scan, fitness, global.background_seed_samples);
    result->evaluations += found.evaluations;
    hypotheses_.count_search();
    // A rival must out-fit a verified track: it joins drop_nats behind, so only a
    // place that explains this scan at least as well joins at all.
    hypotheses_.add(
        found.hypotheses, global.drop_nats,
        [&](const Hypothesis& h) { return past_evidence(h, delta, &result->evaluations); },
        residuals_except(track_id_));
    scans_since_search_ = 0;
  }
  const TrackedHypothesis* dominant = hypotheses_.dominant();
  if (dominant != nullptr && dominant->id == track_id_) {
    if (hypotheses_.size() > 1) result->hypotheses = hypotheses_.report();
    return;
  }
  // Beaten, or no longer ahead by the margin: the track is no longer a promise.
  // Acquisition goes on from the set as it stands (the track keeps its history).
  tracking_ = false;
  tracker_ = nullptr;
  track_id_ = 0;
  scans_since_search_ = 0;
  result->hypotheses = hypotheses_.report();
  result->status =
      hypotheses_.size() >= 2 ? LocalizationStatus::kAmbiguous : LocalizationStatus::kUnverified;
  if (!hypotheses_.empty()) {
    result->pose = hypotheses_.hypotheses().front().pose;
    result->fitness = hypotheses_.hypotheses().front().fitness_m;
  }
}

void GlobalLocalizer::judge_track(LocalizationResult* result) {
  const GlobalSearchConfig& global = config_.global;
  // On probation the tracker's own LOCALIZED is no verification (below).
  const bool verified = result->status == LocalizationStatus::kLocalized && !probation_;
  scans_since_verified_ = verified ? 0 : scans_since_verified_ + 1;
  if (!probation_) {
    unverified_run_ = result->status == LocalizationStatus::kLocalized ? 0 : unverified_run_ + 1;
    if (unverified_run_ < config_.alm.lost_after_unverified) return;
    // The track failed on as many consecutive scans as make the tracker re-anchor.
    // Its own re-verification afterwards checks the odometry between two poses of
    // one window search, not the place: fr079, a track that slid 0.4 m and 27 deg
    // during 25 misfit scans re-verified itself there. It must earn the promise back
    // the way a fix does.
    probation_ = true;
    probation_searches_ = 0;
    probation_scans_since_search_ = global.search_every_scans;  // the first one at once
    pinned_scans_ = 0;
    unverified_run_ = 0;
  }
  if (result->status != LocalizationStatus::kLocalized) return;
  // The fix rule applied to the track: dominant in the set (the rivals found around
  // it joined level), a good fit, pinned down by the scans on evidence_min_scans
  // consecutive scans that do not contradict it (scan_agreement.h), and
  // min_searches searches around it since it failed.
  const TrackedHypothesis* best = hypotheses_.dominant();
  const bool confirmed = best != nullptr && best->id == track_id_ &&
                         best->fitness_m <= global.max_fix_fitness_m && pinned_down(*best) &&
                         probation_searches_ >= global.min_searches &&
                         free_space_consistent(best->pose);
  if (!confirmed) {
    result->status = LocalizationStatus::kUnverified;
    return;
  }
  probation_ = false;
  scans_since_verified_ = 0;
}

void GlobalLocalizer::update_hypotheses(const ScanFitness& fitness, const Pose2& delta,
                                        double novelty, int64_t* evaluations, uint64_t track_id,
                                        const Pose2& track) {
  const GlobalSearchConfig& global = config_.global;
  RefinementConfig refinement;
  refinement.iterations = global.refine_iterations;
  refinement.initial_step_m = 0.05;
  refinement.initial_step_rad = 0.02;
  // The previous scan's unmatched steps; this scan's are counted afresh.
  std::unordered_map<uint64_t, int> unmatched;
  unmatched.swap(unmatched_);
  const auto observe = [&](const TrackedHypothesis& t) -> std::optional<Hypothesis> {
    if (track_id != 0 && t.id == track_id) {
      // The tracker placed and checked it already. It is scored like its rivals, by
      // the fit refined in its basin: the tracker's pose carries a motion prior, and
      // scoring it there let freely refined rivals out-fit a right track (Intel: 3
      // false downgrades of 23-31 scans each).
      Hypothesis h{track, fitness.evaluate(track)};
      ++*evaluations;
      h = refine_pose(fitness, h, refinement, evaluations);
      return Hypothesis{track, h.fitness};
    }
    const Pose2 predicted = t.pose * delta;
    const Hypothesis at_prediction{predicted, fitness.evaluate(predicted)};
    ++*evaluations;
    const Hypothesis h = refine_pose(fitness, at_prediction, refinement, evaluations);
    // The ALM check of section 2.3: the refined motion must agree with the odometry,
    // over the steps since the scans last matched this place (below).
    const auto since = unmatched.find(t.id);
    const int steps = 1 + (since == unmatched.end() ? 0 : since->second);
    if (check_motion(t.pose, h.pose, delta, margins_over(config_.alm, steps)).passed) return h;
    // A match that slid off the odometry is no measurement of this place: the check
    // compares two scans' matches, and one scan's noise minimum beyond the margin
    // (or two matches' errors adding up) says where that scan fits best, not that
    // the robot cannot be here. The place stays where the odometry puts it and is
    // judged by its fit there, as past_evidence() judges a newcomer: a wrong place
    // loses its evidence scan by scan (drop_nats), and over n such steps the pose
    // may be n margins off the odometry (as slide_region() grows). Dropped at once,
    // the true place and its half-turn twin failed one scan's check together, a
    // search (12 of ~20 look-alike minima) found the twin again but not the truth,
    // and the twin, alone, was fixed 18 m off (door corridor, single 270 deg laser,
    // +-5 %, run seed 9000036); or the true place was found again behind its
    // lead and its twin fixed (run seeds 8000033, 8000035).
    unmatched_[t.id] = steps;
    return at_prediction;
  };
  hypotheses_.update(observe, novelty, residuals_except(track_id));
}

const TrackedHypothesis* GlobalLocalizer::fix_candidate() const {
  const TrackedHypothesis* best = hypotheses_.dominant();
  if (best == nullptr || !ready_but_searches(*best)) return nullptr;
  if (best->searches_survived < config_.global.min_searches) return nullptr;
  return best;
}

GlobalLocalizer::FixBlockers GlobalLocalizer::fix_blockers() const {
  FixBlockers out;
  if (tracking_) return out;
  if (hypotheses_.empty()) {
    out.no_hypothesis = true;
    return out;
  }
  const GlobalSearchConfig& global = config_.global;
  constexpr double kSlack = 1e-9;  // as ready_but_searches()
  const TrackedHypothesis& best = hypotheses_.hypotheses().front();
  out.not_dominant = hypotheses_.dominant() == nullptr;
  out.observations = best.observations + kSlack < global.evidence_min_scans;
  out.not_pinned = !pinned_down(best);
  out.contradicted = contradicted(best);
  out.searches = best.searches_survived < global.min_searches;
  out.fitness = best.fitness_m > global.max_fix_fitness_m;
  out.free_space = !free_space_consistent(best.pose);
  out.imprecise = !precise(best);
  out.pinned_scans = best.id == pinned_id_ ? pinned_scans_ : 0;
  out.teleport = teleport_blocked_;
  return out;
}

bool GlobalLocalizer::ready_but_searches(const TrackedHypothesis& best) const {
  const GlobalSearchConfig& global = config_.global;
  // The observation count carries rounding from summing novelty shares.
  constexpr double kSlack = 1e-9;
  return best.observations + kSlack >= global.evidence_min_scans &&
         best.fitness_m <= global.max_fix_fitness_m && pinned_down(best) &&
         free_space_consistent(best.pose) && precise(best);
}

bool GlobalLocalizer::matched(uint64_t id) const { return unmatched_.count(id) == 0; }

const FusedPose* GlobalLocalizer::fused_pose(uint64_t id) const {
  const auto it = fused_.find(id);
  return it == fused_.end() ? nullptr : &it->second.fused;
}

bool GlobalLocalizer::precise(const TrackedHypothesis& best) const {
  // A LOCALIZED pose promises to be as close to the truth as the ALM check lets a
  // verified pose disagree with the odometry (alm.max_translation_error_m, _rad:
  // the paper's 15 cm / 15 deg, also what the benches score a pose against). The
  // fix must know its pose that well with high confidence: three sigma of the fused
  // covariance (its longest position axis, and the heading) inside those margins.
  // The single latest scan's sigma said 8 cm, and its match was 15.6 cm off along a
  // corridor it saw with a few beams (office, Pepper +-5 %); demanding this of each
  // scan by itself cut coverage (office Pepper +-5 %: 80.7 -> 58.1 %), the scans of
  // the run fused together know it.
  const FusedPose* fused = fused_pose(best.id);
  if (fused == nullptr) return false;
  // An estimate that started again (a match its scans disagreed with beyond chance,
  // fuse_hypotheses()) is one scan's word until as many scans as a fix needs agree
  // with it: restarted on a match 16 cm off at a 2 cm sigma, it was fixed there on
  // that scan (twin_alcoves, single 270 deg laser, +-5 %, run seed 4000022).
  if (fused->measurements < config_.global.evidence_min_scans) return false;
  return within_fix_margins(fused->covariance);
}

bool GlobalLocalizer::within_fix_margins(const PoseCovariance& covariance) const {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> position(covariance.topLeftCorner<2, 2>());
  const double sigma_m = std::sqrt(std::max(0.0, position.eigenvalues().maxCoeff()));
  const double sigma_rad = std::sqrt(std::max(0.0, covariance(2, 2)));
  constexpr double kSigmas = 3.0;
  return kSigmas * sigma_m <= config_.alm.max_translation_error_m &&
         kSigmas * sigma_rad <= config_.alm.max_rotation_error_rad;
}

void GlobalLocalizer::fuse_hypotheses(const ScanFitness* fitness, const Pose2& delta,
                                      double novelty) {
  // A measurement this far from the estimate (the chi-square 99.9 % point for 3
  // degrees of freedom) says the two are not one place: the hypothesis was carried
  // into another basin, and its estimate starts again from the scan.
  constexpr double kInconsistentNees = 16.27;
  std::unordered_map<uint64_t, FusedTrack> next;
  next.reserve(hypotheses_.size());
  for (const TrackedHypothesis& h : hypotheses_.hypotheses()) {
    const auto old = fused_.find(h.id);
    if (old != fused_.end() && old->second.scan == scan_count_) {
      next.emplace(h.id, old->second);  // carried to this scan already
      continue;
    }
    const std::optional<PoseCovariance> measured = fitness != nullptr && matched(h.id)
                                                       ? match_pose_covariance(*fitness, h.pose)
                                                       : std::nullopt;
    FusedTrack track;
    track.scan = scan_count_;
    if (old == fused_.end()) {
      if (!measured) continue;  // starts on its next scan with a match
      track.fused = FusedPose{h.pose, *measured, 1};
    } else {
      track.fused = predict_fused(old->second.fused, delta, config_.mcl.odometry_noise);
      // A scan from a viewpoint the recent scans had (novelty w < 1) shares their
      // errors: it counts as w of a measurement (observation_novelty.h), and a robot
      // at rest adds nothing. Nothing is fused without a match.
      if (measured && novelty > 0.0) {
        const PoseCovariance r = *measured / novelty;
        if (innovation_nees(track.fused, h.pose, r) > kInconsistentNees) {
          track.fused = FusedPose{h.pose, *measured, 1};
        } else {
          track.fused = fuse_measurement(track.fused, h.pose, r);
        }
      }
    }
    next.emplace(h.id, track);
  }
  fused_ = std::move(next);
}

bool GlobalLocalizer::pinned_down(const TrackedHypothesis& best) const {
  return best.id == pinned_id_ && pinned_scans_ >= config_.global.evidence_min_scans &&
         !contradicted(best);
}

bool GlobalLocalizer::contradicted(const TrackedHypothesis& best) const {
  return scan_contradicts(hypotheses_, best, config_.global);
}

bool GlobalLocalizer::leans_on_unseen_walls(const ScanFitness& fitness, const Pose2& pose,
                                            const PoseCovariance& match) const {
  // A beam the pose puts through a wall ends near a wall it could not have reached,
  // and the likelihood field scores it all the same: the door corridor's recesses
  // behind the robot, whose beams a pose 17 cm too far east sent through the
  // corridor wall to end beside the recess's face, gave that pose 85 % of its
  // information along the corridor (sigma 2.5 cm; the end wall, the only true
  // witness, said 6 cm), and it was fixed 16 cm off (--odom-error seed 1, run
  // 1000011, single 270 deg laser, +-5 %). Such a scan pins nothing down. It still
  // counts in the fused pose as it is (dropping those beams there favours a pose
  // that is off, for the beams it drops are the ones that contradict it).
  std::vector<Eigen::Vector2f> reachable;
  reachable.reserve(beams_.size());
  for (const BeamRay& beam : beams_) {
    if (!crosses_wall(beam, pose, *distance_, free_space_)) reachable.push_back(beam.end);
  }
  if (reachable.size() == beams_.size()) return false;
  const std::optional<PoseCovariance> seen = match_pose_covariance(fitness, pose, reachable);
  if (!seen) return true;
  // The largest ratio of the two variances over all directions: the largest
  // eigenvalue of match^-1/2 seen match^-1/2.
  const Eigen::LLT<Eigen::Matrix3d> whitening(match);
  if (whitening.info() != Eigen::Success) return true;
  const Eigen::Matrix3d l_inverse = whitening.matrixL().solve(Eigen::Matrix3d::Identity());
  const Eigen::Matrix3d ratio = l_inverse * *seen * l_inverse.transpose();
  constexpr double kHalfTheInformation = 2.0;
  if (!(Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(ratio).eigenvalues().maxCoeff() >
        kHalfTheInformation)) {
    return false;
  }
  // Leaning on them matters only where the beams it can see would not know the pose
  // as well as a fix must: in clutter and behind glass a real log's true pose sends
  // many beams through its map's walls and still sees plenty (fr079's window at
  // scan 874, seed 3: without this its re-fix came 56 scans later).
  return !within_fix_margins(*seen);
}

bool GlobalLocalizer::free_space_consistent(const Pose2& pose) const {
  return through_wall_share(beams_, pose, *distance_, free_space_) <=
         config_.global.max_fix_through_wall_share;
}

const TrackedHypothesis* GlobalLocalizer::best_for_pinning() const {
  // The best, dominant or not: whether the scans pin its pose down is a question
  // about its basin, not about its rivals, so its run of pinned scans may begin
  // before it leads by the margin (the fix asks for both at once). Counting only
  // once it dominated added evidence_min_scans scans to every fix after the lead
  // was already there (office: the lead at scan 18, the fix at scan 21).
  return hypotheses_.empty() ? nullptr : &hypotheses_.hypotheses().front();
}

void GlobalLocalizer::count_pinned(const ScanFitness& fitness, const TrackedHypothesis* best) {
  // A LOCALIZED pose is a promise about one place: one the scans cannot pin down
  // (sliding along a corridor, its covariance as wide as the search space) is in no
  // basin yet, however well it leads (office, Pepper +-5 %: fixed 20 cm off along
  // a corridor with a 5 m sigma). Three sigma must fit inside one basin: of the
  // scan's own covariance, or of the place's pose fused over the scans it was
  // followed through (pose_fusion.h), which is what those scans know together. A
  // narrow sensor sees along a corridor with a door jamb on one scan and a corner
  // on the next, never with two points on every scan (the one-point rule,
  // seen_information()): demanding it of each scan by itself held office fixes
  // with Pepper back by about 30 scans after the first unique observation
  // (coverage after it 51-58 %). How accurate the fix is stays precise()'s test
  // (three sigma of the fused covariance inside the ALM margins, on enough scans
  // since its estimate last started); carrying the run's covariance through the
  // ALM margins instead fixed a newcomer 18 cm off along that corridor, three
  // scans after it was found.
  const GlobalSearchConfig& global = config_.global;
  bool pinned = false;
  // A place its scan did not match (update_hypotheses()) is not pinned by it.
  if (best != nullptr && matched(best->id)) {
    const auto in_one_basin = [&](const PoseCovariance& c) {
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> position(c.topLeftCorner<2, 2>());
      const double sigma_m = std::sqrt(std::max(0.0, position.eigenvalues().maxCoeff()));
      const double sigma_rad = std::sqrt(std::max(0.0, c(2, 2)));
      return 3.0 * sigma_m <= global.separation_m && 3.0 * sigma_rad <= global.separation_rad;
    };
    const std::optional<PoseCovariance> match = match_pose_covariance(fitness, best->pose);
    if (match) pinned = in_one_basin(*match);
    const auto fused = fused_.find(best->id);
    if (!pinned && fused != fused_.end() && fused->second.scan == scan_count_) {
      pinned = in_one_basin(fused->second.fused.covariance);
    }
    // A pose the scan pins down in a basin it says is not the best one is no promise
    // either: each scan of the run must agree (contradicted()), and must find it
    // as good an explanation as the fix needs (max_fix_fitness_m, free space), not
    // the fix scan alone. With the confirming searches run back to back on one scan
    // those were checked on one scan only, and a lone place 23 m off among fr079's
    // clutter (seed 2: its beams through walls on 5 of the 6 scans before, a fit of
    // 1.08 on one) was fixed on the first scan that passed both.
    pinned = pinned && !contradicted(*best) && best->fitness_m <= global.max_fix_fitness_m &&
             free_space_consistent(best->pose) &&
             !(match && leans_on_unseen_walls(fitness, best->pose, *match));
  }
  if (!pinned) {
    pinned_scans_ = 0;
    return;
  }
  if (best->id != pinned_id_) {
    pinned_id_ = best->id;
    pinned_scans_ = 0;
  }
  ++pinned_scans_;
}

bool GlobalLocalizer::awaits_confirmation() const {
  const TrackedHypothesis* best = hypotheses_.dominant();
  if (best != nullptr && ready_but_searches(*best) &&
      best->searches_survived < config_.global.min_searches) {
    return true;
  }
  const TrackedHypothesis* hinted = hinted_fix_candidate(/*count_searches=*/false);
  return hinted != nullptr && hinted->searches_survived < config_.global.min_searches;
}

const TrackedHypothesis* GlobalLocalizer::hinted_fix_candidate(bool count_searches) const {
  if (!hint_ || hypotheses_.empty()) return nullptr;
  const GlobalSearchConfig& global = config_.global;
  // Best first: a place outside the region that explains the scans better wins.
  const TrackedHypothesis& best = hypotheses_.hypotheses().front();
  if (!hint_->contains(best.pose)) return nullptr;
  for (const TrackedHypothesis& other : hypotheses_.hypotheses()) {
    if (other.id == best.id || !hint_->contains(other.pose)) continue;
    if (other.evidence > best.evidence - global.dominance_nats) return nullptr;
  }
  // The hint stands in for the independent observations, never for the scans'
  // own verdict: enough scans, and the pose pinned down on them (count_pinned()).
  if (best.age_scans < global.evidence_min_scans) return nullptr;
  if (!pinned_down(best)) return nullptr;
  if (count_searches && best.searches_survived < global.min_searches) return nullptr;
  if (best.fitness_m > global.max_fix_fitness_m) return nullptr;
  if (!free_space_consistent(best.pose)) return nullptr;
  if (!precise(best)) return nullptr;
  return &best;
}

Status GlobalLocalizer::start_tracker(const Pose2& pose,
                                      const std::optional<PoseCovariance>& covariance,
                                      const Scan& scan) {
  if (config_.global.tracker == GlobalTracker::kAlm) {
    alm_tracker_->reset();
    static_cast<AlmLocalizer*>(alm_tracker_.get())->start_tracking(pose, covariance);
    tracker_ = alm_tracker_.get();
    tracking_ = true;
    return Status::Ok();
  }
  LocalizationResult ignored;
  return start_mcl(pose, scan, &ignored);
}

Status GlobalLocalizer::start_mcl(const Pose2& pose, const Scan& scan, LocalizationResult* result) {
  LocalizerConfig mcl = tracker_config(config_);
  mcl.optimizer.kind = OptimizerKind::kMcl;
  mcl.mcl.global_localization = false;
  mcl.initial_pose = pose;
  // tracker_config() keeps config.distance, so the filter reads the prepared field.
  mcl_tracker_ = std::make_unique<MonteCarloLocalizer>(mcl, prepared_->distance, prepared_->space);
  // The filter's first update weighs this scan at the fix (amcl weighs its first scan at once).
  *result = mcl_tracker_->process(scan, Pose2());
  tracker_ = mcl_tracker_.get();
  tracking_ = true;
  return Status::Ok();
}

}  // namespace psoloc
