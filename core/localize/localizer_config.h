#pragma once

// LocalizerConfig: every parameter of a localization session, with Table 1's
// defaults. Every field is a row of core/config/config_schema.h, which the YAML,
// the wire form and the validator (core/config/config_validation.h) walk.

#include <cstdint>
#include <optional>
#include <string>

#include "core/distance/nearest_wall_distance.h"
#include "core/fitness/fitness.h"
#include "core/geometry/pose2.h"
#include "core/localize/global_config.h"
#include "core/localize/mcl_config.h"
#include "core/optimize/optimizer_config.h"
#include "core/scan/beam_selection.h"

namespace psoloc {

enum class AlmCheck {
  kSe2,        // default: prev^-1 * new against the odometry delta, both in the earlier frame
  kMagnitude,  // the paper's form: | |dp_a| - |dp_r| | and | |dw_a| - |dw_r| |
};

struct AlmConfig {
  bool enabled = true;
  AlmCheck check = AlmCheck::kSe2;
  double max_translation_error_m = 0.15;               // delta p < 15 cm (section 2.3)
  double max_rotation_error_rad = 0.2617993877991494;  // delta omega < 15 deg
  int max_repeats = 20;                                // cap on reruns per scan; then kUnverified
  int lost_after_unverified = 3;                       // k consecutive unverified scans -> kLost
  // An Algorithm 4 pair is formed only once the accumulated odometry since the
  // anchor scan reaches either threshold: with less motion two wrong estimates
  // agree with the odometry as easily as two right ones.
  double min_pair_translation_m = 0.10;
  double min_pair_rotation_rad = 0.17453292519943295;  // 10 deg
  // Multi-hypothesis ALM: check this many distinct minima of one swarm before a
  // rerun (1 = the paper: only the global best). Minima closer than
  // hypothesis_separation_m / _rad to a better one are the same hypothesis.
  int hypotheses = 1;
  double hypothesis_separation_m = 0.3;
  double hypothesis_separation_rad = 0.5;
  // Only minima whose fitness is within this of the run's best are candidates: the
  // check must pick among good explanations of the scan, never accept a poor one
  // just because it agrees with the odometry (a kidnapped robot would pass).
  double hypothesis_fitness_margin_m = 0.02;
  // Twin gate for Algorithm 4 (non-paper; 0 = off). Agreeing with the odometry is
  // no proof: where the room has a half-turn look-alike both scans of a pair can
  // land on the twin, and the twin pair's relative motion matches the odometry
  // exactly. Only fitness tells them apart. A consistent pair whose mean fitness
  // is above pair_fitness_gate_m is held while the pair is searched again, at most
  // gate_repeats more times (each a counted repeat), and the best-fitting
  // consistent pair seen is accepted.
  double pair_fitness_gate_m = 0.0;
  int gate_repeats = 3;
  // Algorithm 4 reruns both scans from scratch; with pooling, the distinct minima
  // of earlier repeats of the same pair stay candidates (at most pool_capacity per
  // scan), so a basin found once is not lost to the next run's randomness.
  bool pool_hypotheses = false;
  int pool_capacity = 16;
  // ALM over a window (continuous tracking; 0 = off, the paper's one-step check): a
  // tracked pose must also agree with the odometry composed over the last
  // window_scans scans, from the track's pose that many scans back, within the
  // margins times sqrt(scans). Each step may disagree by up to the margins, so a
  // track can slip by just under them on every scan (a turn the scan match
  // under-rotates, odometry that stalls for a few scans and then catches up in one
  // step) and pass every one-step check. Independent per-step disagreements of
  // that size add up like a random walk, as sqrt(n) of one step; a slip adds up
  // linearly and leaves the bound after a few scans (alm_window.h).
  int window_scans = 0;

  bool operator==(const AlmConfig&) const = default;
};

struct TrackingConfig {
  // Algorithm 5 searches the whole map (the paper). With a window > 0 it searches
  // only +- window_m / window_rad around the odometry prediction, for large maps.
  double window_m = 0.0;
  double window_rad = 0.0;
  // Continuous tracking (off = the paper's Algorithm 5 with kLost after
  // alm.lost_after_unverified failures). On: every scan after the first fix gets a
  // pose, predicted from the last *tracked* pose; a failed ALM check gives
  // kUnverified and tracking goes on. After alm.lost_after_unverified failures the
  // track re-anchors on itself and is verified again like an Algorithm 4 pair (once
  // alm.min_pair_* motion has accumulated); only lost_after_reanchors re-anchors
  // without a verification in between, or a fitness above lost_fitness_m, give kLost.
  bool continuous = false;
  int lost_after_reanchors = 3;
  // Eq. (3) above this never verifies, and such failures give kLost; 0 = no limit.
  double lost_fitness_m = 0.0;
  int max_repeats = 1;  // continuous: reruns per scan (alm.max_repeats is for Algorithm 4)
  // Motion prior (motion_prior.h) in the tracking objective; weight 0 = off.
  double prior_weight_m = 0.0;
  double prior_sigma_m = 0.05;
  double prior_sigma_rad = 0.05;
  // Start from LocalizerConfig::initial_pose as if verified (a known start pose,
  // like amcl's initial pose) instead of global Algorithm 4.
  bool start_from_initial_pose = false;

  bool operator==(const TrackingConfig&) const = default;
};

struct RefinementConfig {
  // Local refinement of the optimizer's best (pattern search on Eq. 3): 0 = off.
  int iterations = 0;
  double initial_step_m = 0.02;
  double initial_step_rad = 0.02;

  bool operator==(const RefinementConfig&) const = default;
};

struct LocalizerConfig {
  OptimizerConfig optimizer;
  AlmConfig alm;
  TrackingConfig tracking;
  RefinementConfig refinement;
  BeamSelection beams;
  FitnessConfig fitness;
  DistanceConfig distance;
  MclConfig mcl;  // OptimizerKind::kMcl only
  // Building-scale global search (GlobalLocalizer) for PSO / GA / GEO; off by default.
  GlobalSearchConfig global;
  uint64_t seed = 1;
  // Dead reckoning (OptimizerKind::kOdometry) starts here; the paper recalibrates
  // its odometry at M1.
  Pose2 initial_pose;
  bool record_swarm = false;  // fill LocalizationResult::swarm / convergence

  bool operator==(const LocalizerConfig&) const = default;
};

// The paper's configuration: Table 1, FOV 44 deg (central 11 of 15 segments),
// 3.5 m usable range, the paper's magnitude check, equidistant wall points, plain
// Eq. (3), one hypothesis, no refinement, no early stopping.
LocalizerConfig paper_preset();
// Algorithm 4 as psoloc tunes it for the bundled 4 x 3.2 m room: a verified pair
// of scans, then Algorithm 5. Fast, and right where the room has no look-alike;
// on repeated structure the pair can land on the twin and pass the check. For
// pair experiments (bench paper, LocalizeOnce on a known room); not the default.
LocalizerConfig room_preset();
// What psoloc runs without flags, on any map: room_preset()'s swarm and fitness,
// the global search with multi-hypothesis ALM (GlobalLocalizer: LOCALIZED only for a
// dominant hypothesis, else AMBIGUOUS), a windowed continuous Algorithm 5 with
// failure detection, 60 beams.
LocalizerConfig default_preset();

Result<AlmCheck> parse_alm_check(const std::string& name);
std::string to_string(AlmCheck check);

}  // namespace psoloc
