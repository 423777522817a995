#include "core/localize/alm_localizer.h"

#include <chrono>
#include <limits>

#include "core/geometry/angle.h"
#include "core/localize/alm_check.h"
#include "core/localize/local_refinement.h"
#include "core/localize/motion_prior.h"
#include "core/localize/pose_covariance.h"
#include "core/scan/beam_selection.h"

namespace psoloc {

namespace {

double elapsed_ms(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

}  // namespace

AlmLocalizer::AlmLocalizer(LocalizerConfig config,
                           std::shared_ptr<const NearestWallDistance> distance,
                           std::shared_ptr<const SearchSpace> space,
                           std::unique_ptr<Optimizer> optimizer)
    : config_(config),
      distance_(std::move(distance)),
      space_(std::move(space)),
      optimizer_(std::move(optimizer)),
      search_(*optimizer_, *space_, config_),
      rng_(config_.seed),
      window_(config_.alm.window_scans) {}

void AlmLocalizer::reset() {
  rng_ = Rng(config_.seed);
  localized_ = false;
  anchor_.reset();
  last_verified_ = Pose2();
  motion_since_verified_ = Pose2();
  consecutive_unverified_ = 0;
  first_scan_ = true;
  track_ = Pose2();
  track_covariance_.reset();
  odometry_scale_.reset();
  reanchored_ = false;
  reanchors_ = 0;
  window_.clear();
}

void AlmLocalizer::start_tracking(const Pose2& pose,
                                  const std::optional<PoseCovariance>& covariance) {
  localized_ = true;
  anchor_.reset();
  last_verified_ = pose;
  motion_since_verified_ = Pose2();
  consecutive_unverified_ = 0;
  first_scan_ = false;
  track_ = pose;
  track_covariance_ = covariance;
  odometry_scale_.reset();
  reanchored_ = false;
  reanchors_ = 0;
  window_.clear();
  window_.push(pose);
}

LocalizationResult AlmLocalizer::process(const Scan& scan, const Pose2& odometry_delta) {
  const auto start = std::chrono::steady_clock::now();
  const bool first = first_scan_;
  if (first && config_.tracking.start_from_initial_pose) start_tracking(config_.initial_pose);
  const Pose2 delta = first ? Pose2() : odometry_delta;
  first_scan_ = false;
  if (anchor_) anchor_->motion_since = anchor_->motion_since * delta;
  motion_since_verified_ = motion_since_verified_ * delta;
  window_.move(delta);

  LocalizationResult result;
  ScanFitness fitness(*distance_, space_.get(), config_.fitness);
  fitness.set_points(select_wall_points(scan, config_.beams));
  // The track's pose before this scan's motion: continuous tracking's prediction
  // (and its covariance) moves on from it.
  const Pose2 previous_track = track_;
  bool tracked = false;

  if (fitness.point_count() < kMinWallPoints) {
    // Nothing to match: carry the motion forward and say so.
    if (localized_ && config_.tracking.continuous) {
      // Dead reckoning through the gap; nothing was checked, nothing failed.
      track_ = track_ * delta;
      result.status = LocalizationStatus::kUnverified;
      result.has_pose = true;
      result.pose = track_;
      result.fitness = std::numeric_limits<double>::infinity();
      window_.push(track_);
    } else if (localized_) {
      result.has_pose = true;
      result.pose = last_verified_ * motion_since_verified_;
      result.fitness = std::numeric_limits<double>::infinity();
      count_unverified(&result);
    } else {
      result.status = LocalizationStatus::kNeedMoreData;
    }
  } else if (!config_.alm.enabled) {
    process_plain(fitness, &result);
  } else if (localized_ && config_.tracking.continuous) {
    process_continuous(fitness, delta, &result);
    tracked = localized_;
  } else if (localized_) {
    process_tracking(fitness, &result);
  } else {
    process_initial(fitness, scan.timestamp_s, &result);
  }
  if (localized_ && config_.tracking.continuous && result.has_pose) {
    track_covariance(fitness, previous_track, delta, tracked, &result);
  } else {
    track_covariance_.reset();
    odometry_scale_.reset();
  }
  attach_scan_covariance(fitness, &result);
  result.compute_ms = elapsed_ms(start);
  return result;
}

void AlmLocalizer::track_covariance(const ScanFitness& fitness, const Pose2& previous,
                                    const Pose2& delta, bool matched, LocalizationResult* result) {
  // The track's pose minimizes Eq. (3) + the motion prior, so it knows what the
  // prediction knows as well as what the scan shows, and its covariance must say
  // both (TrackedFit). Where the scan sees a direction poorly the prior holds the
  // pose there, and the scan's own covariance was too wide for the tracked pose:
  // mean NEES 2.0-2.1 on the hand paths at seeds 1, 2 and 4 (door corridor +-1 %
  // 0.9-1.1); 2.9 with the prediction carried. The odometry's share of its noise
  // model is what the track's corrections show (OdometryNoiseScale): the model in
  // full (amcl's 0.2) gave 1.0.
  if (!track_covariance_) {
    // No covariance to predict from: the scan's own, from which the next moves on.
    track_covariance_ = result->covariance = scan_pose_covariance(fitness, result->pose);
    return;
  }
  const PoseCovariance moved =
      propagate_covariance(*track_covariance_, previous, delta, OdometryNoise{0.0, 0.0, 0.0, 0.0});
  const PoseCovariance model_noise =
      propagate_covariance(PoseCovariance::Zero(), previous, delta, config_.mcl.odometry_noise);
  const Pose2 prediction = previous * delta;
  const std::optional<TrackedFit> fit =
      matched ? tracked_fit(fitness, result->pose, motion_prior(prediction)) : std::nullopt;
  if (matched && !fit) {
    // No prior: the pose is the scan's match, and its covariance the scan's.
    track_covariance_ = result->covariance = scan_pose_covariance(fitness, result->pose);
    return;
  }
  if (fit) {
    const Eigen::Vector3d correction(result->pose.x - prediction.x, result->pose.y - prediction.y,
                                     angle_diff(result->pose.theta, prediction.theta));
    const double without_noise = fit->correction_covariance(moved).trace();
    odometry_scale_.add(correction.squaredNorm(), without_noise,
                        fit->correction_covariance(moved + model_noise).trace() - without_noise);
  }
  const PoseCovariance predicted = moved + odometry_scale_.scale() * model_noise;
  // Dead reckoning through a scan without wall points: the odometry's word only.
  track_covariance_ = fit ? fit->pose_covariance(predicted) : predicted;
  result->covariance = track_covariance_;
}

MotionPrior AlmLocalizer::motion_prior(const Pose2& prediction) const {
  const TrackingConfig& tracking = config_.tracking;
  return {prediction, tracking.prior_weight_m, tracking.prior_sigma_m, tracking.prior_sigma_rad};
}

void AlmLocalizer::process_plain(const ScanFitness& fitness, LocalizationResult* result) {
  // Vanilla optimizer: nothing verifies the estimate, so it is accepted as is.
  const PoseSearchResult search = search_.search(fitness, std::nullopt, rng_.derive_seed());
  record(search, result);
  result->status = LocalizationStatus::kLocalized;
  result->has_pose = true;
  result->pose = search.hypotheses.front().pose;
  result->fitness = search.hypotheses.front().fitness;
}

void AlmLocalizer::process_initial(const ScanFitness& fitness, double timestamp_s,
                                   LocalizationResult* result) {
  if (!anchor_) {
    anchor_ = Anchor{timestamp_s, fitness.points(), Pose2()};
    result->status = LocalizationStatus::kNeedMoreData;
    return;
  }
  if (!enough_motion(anchor_->motion_since)) {
    result->status = LocalizationStatus::kNeedMoreData;
    return;
  }
  // Algorithm 4: both scans are searched from scratch on every repeat.
  ScanFitness anchor_fitness(*distance_, space_.get(), config_.fitness);
  anchor_fitness.set_points(anchor_->points);
  std::optional<Hypothesis> best_second;
  std::vector<Hypothesis> first_pool;
  std::vector<Hypothesis> second_pool;
  PairAcceptance acceptance(config_.alm);
  for (int repeat = 0; repeat <= config_.alm.max_repeats; ++repeat) {
    const PoseSearchResult first = search_.search(anchor_fitness, std::nullopt, rng_.derive_seed());
    const PoseSearchResult second = search_.search(fitness, std::nullopt, rng_.derive_seed());
    result->evaluations += first.evaluations;
    record(second, result);
    if (!best_second || second.hypotheses.front().fitness < best_second->fitness) {
      best_second = second.hypotheses.front();
    }
    // Multi-hypothesis: the best consistent pair among the distinct minima (of this
    // repeat, or pooled over the repeats); the twin gate may hold it (alm_check.h).
    if (config_.alm.pool_hypotheses) {
      merge_hypotheses(&first_pool, first.hypotheses, config_.alm.pool_capacity,
                       config_.alm.hypothesis_separation_m, config_.alm.hypothesis_separation_rad);
      merge_hypotheses(&second_pool, second.hypotheses, config_.alm.pool_capacity,
                       config_.alm.hypothesis_separation_m, config_.alm.hypothesis_separation_rad);
    } else {
      first_pool = first.hypotheses;
      second_pool = second.hypotheses;
    }
    std::optional<PosePair> accepted = acceptance.offer(
        best_consistent_pair(first_pool, second_pool, anchor_->motion_since, config_.alm));
    // Out of repeats: the best consistent pair the gate held is still verified.
    if (!accepted && repeat == config_.alm.max_repeats) accepted = acceptance.held();
    if (accepted) {
      const Hypothesis* accepted_first = &accepted->first;
      const Hypothesis* accepted_second = &accepted->second;
      result->status = LocalizationStatus::kLocalized;
      result->has_pose = true;
      result->pose = accepted_second->pose;
      result->fitness = accepted_second->fitness;
      result->anchor = AnchorEstimate{anchor_->timestamp_s, accepted_first->pose};
      localized_ = true;
      last_verified_ = accepted_second->pose;
      track_ = accepted_second->pose;
      reanchored_ = false;
      reanchors_ = 0;
      motion_since_verified_ = Pose2();
      consecutive_unverified_ = 0;
      anchor_.reset();
      return;
    }
    if (repeat < config_.alm.max_repeats) ++result->repeats;
  }
  // Capped: report the best estimate as unverified and start a fresh pair from
  // this scan, so a stale anchor's odometry drift cannot block acquisition. The new
  // anchor is this scan, with this scan's timestamp: a later verified pair reports
  // its pose at this time, not at the old anchor's.
  result->status = LocalizationStatus::kUnverified;
  result->has_pose = true;
  result->pose = best_second->pose;
  result->fitness = best_second->fitness;
  anchor_ = Anchor{timestamp_s, fitness.points(), Pose2()};
}

void AlmLocalizer::process_tracking(const ScanFitness& fitness, LocalizationResult* result) {
  // Algorithm 5: one run per repeat, checked against the last verified pose.
  const Pose2 prediction = last_verified_ * motion_since_verified_;
  std::optional<Hypothesis> best;
  for (int repeat = 0; repeat <= config_.alm.max_repeats; ++repeat) {
    const PoseSearchResult search =
        search_.search(fitness, tracking_window(prediction), rng_.derive_seed());
    record(search, result);
    for (const Hypothesis& h : search.hypotheses) {
      if (check_motion(last_verified_, h.pose, motion_since_verified_, config_.alm).passed) {
        result->status = LocalizationStatus::kLocalized;
        result->has_pose = true;
        result->pose = h.pose;
        result->fitness = h.fitness;
        last_verified_ = h.pose;
        motion_since_verified_ = Pose2();
        consecutive_unverified_ = 0;
        return;
      }
    }
    if (!best || search.hypotheses.front().fitness < best->fitness) {
      best = search.hypotheses.front();
    }
    if (repeat < config_.alm.max_repeats) ++result->repeats;
  }
  result->has_pose = true;
  result->pose = best->pose;
  result->fitness = best->fitness;
  count_unverified(result);
}

void AlmLocalizer::process_continuous(const ScanFitness& fitness, const Pose2& delta,
                                      LocalizationResult* result) {
  const TrackingConfig& tracking = config_.tracking;
  const Pose2 prediction = track_ * delta;
  const MotionPrior prior = motion_prior(prediction);
  const MotionPrior* prior_ptr = tracking.prior_weight_m > 0.0 ? &prior : nullptr;
  // From a verified pose every scan is checked against the odometry accumulated
  // since it (Algorithm 5). From a re-anchored, unverified pose the check is an
  // Algorithm 4 pair and needs as much motion as one.
  const bool can_verify = !reanchored_ || enough_motion(motion_since_verified_);

  // The basin nearest the prediction, found by descending from it: on a flat
  // corridor it is the one the robot is in, whatever the window's best says.
  Hypothesis best{prediction, fitness.evaluate(prediction) + prior.penalty(prediction)};
  ++result->evaluations;
  best = refine_pose(fitness, best, config_.refinement, &result->evaluations, prior_ptr);
  std::vector<Hypothesis> candidates{best};
  for (int repeat = 0; repeat <= tracking.max_repeats; ++repeat) {
    const PoseSearchResult search =
        search_.search(fitness, tracking_window(prediction), rng_.derive_seed(), prior_ptr);
    record(search, result);
    candidates.insert(candidates.end(), search.hypotheses.begin(), search.hypotheses.end());
    std::stable_sort(
        candidates.begin(), candidates.end(),
        [](const Hypothesis& a, const Hypothesis& b) { return a.fitness < b.fitness; });
    best = candidates.front();
    if (!can_verify) break;
    for (const Hypothesis& h : candidates) {
      if (h.fitness > best.fitness + config_.alm.hypothesis_fitness_margin_m) break;
      // A window always holds a pose near the prediction; it verifies nothing when
      // the scan does not fit there (a kidnapped robot).
      if (tracking.lost_fitness_m > 0.0 && fitness.evaluate(h.pose) > tracking.lost_fitness_m) {
        continue;
      }
      if (check_motion(last_verified_, h.pose, motion_since_verified_, config_.alm).passed &&
          window_.check(h.pose, config_.alm).passed) {
        accept_verified(h, fitness, result);
        return;
      }
    }
    if (repeat < tracking.max_repeats) ++result->repeats;
  }
  track_ = best.pose;
  window_.push(track_);
  result->status = LocalizationStatus::kUnverified;
  result->has_pose = true;
  result->pose = best.pose;
  result->fitness = fitness.evaluate(best.pose);  // Eq. (3), without the prior
  ++result->evaluations;
  if (!can_verify) return;  // waiting for motion since the re-anchor: nothing failed
  ++consecutive_unverified_;
  const bool misfit = tracking.lost_fitness_m > 0.0 && result->fitness > tracking.lost_fitness_m;
  if (consecutive_unverified_ < config_.alm.lost_after_unverified) return;
  consecutive_unverified_ = 0;
  if (misfit || ++reanchors_ > tracking.lost_after_reanchors) {
    // The scans no longer fit near the track, or it never re-verifies: kidnapped or
    // badly slipped. Global Algorithm 4 again.
    result->status = LocalizationStatus::kLost;
    localized_ = false;
    anchor_.reset();
    reanchored_ = false;
    reanchors_ = 0;
    window_.clear();
    return;
  }
  // The odometry since the last verified pose has drifted past the margins (or the
  // track slid). Re-anchor on the track; it must verify again as a pair.
  last_verified_ = track_;
  motion_since_verified_ = Pose2();
  reanchored_ = true;
}

void AlmLocalizer::accept_verified(const Hypothesis& h, const ScanFitness& fitness,
                                   LocalizationResult* result) {
  result->status = LocalizationStatus::kLocalized;
  result->has_pose = true;
  result->pose = h.pose;
  result->fitness = fitness.evaluate(h.pose);  // Eq. (3), without the prior
  ++result->evaluations;
  last_verified_ = h.pose;
  track_ = h.pose;
  motion_since_verified_ = Pose2();
  consecutive_unverified_ = 0;
  reanchored_ = false;
  reanchors_ = 0;
  window_.push(h.pose);
}

void AlmLocalizer::count_unverified(LocalizationResult* result) {
  result->status = LocalizationStatus::kUnverified;
  ++consecutive_unverified_;
  if (consecutive_unverified_ >= config_.alm.lost_after_unverified) {
    // Kidnapped or badly slipped: forget the track and re-acquire with Algorithm 4.
    result->status = LocalizationStatus::kLost;
    localized_ = false;
    consecutive_unverified_ = 0;
    anchor_.reset();
  }
}

void AlmLocalizer::record(const PoseSearchResult& search, LocalizationResult* result) const {
  result->evaluations += search.evaluations;
  if (!config_.record_swarm) return;
  result->convergence = search.run.convergence;
  result->swarm.clear();
  const Eigen::MatrixXd& population = search.run.final_population;
  for (Eigen::Index k = 0; k < population.cols(); ++k) {
    result->swarm.emplace_back(population(0, k), population(1, k), population(2, k));
  }
}

bool AlmLocalizer::enough_motion(const Pose2& motion) const {
  return motion.translation_norm() >= config_.alm.min_pair_translation_m ||
         std::abs(motion.theta) >= config_.alm.min_pair_rotation_rad;
}

std::optional<SearchWindow> AlmLocalizer::tracking_window(const Pose2& prediction) const {
  if (config_.tracking.window_m <= 0.0) return std::nullopt;
  return SearchWindow{prediction, config_.tracking.window_m, config_.tracking.window_rad};
}

}  // namespace psoloc
