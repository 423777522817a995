#pragma once

// LocalizerConfig: every parameter of a localization session, with Table 1's
// defaults. The config YAML, the gRPC SessionConfig and the presets all fill this.

#include <cstdint>
#include <optional>
#include <string>

#include "core/distance/nearest_wall_distance.h"
#include "core/fitness/fitness.h"
#include "core/geometry/pose2.h"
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
};

struct TrackingConfig {
  // Algorithm 5 searches the whole map (the paper). With a window > 0 it searches
  // only +- window_m / window_rad around the odometry prediction, for large maps.
  double window_m = 0.0;
  double window_rad = 0.0;
};

struct RefinementConfig {
  // Local refinement of the optimizer's best (pattern search on Eq. 3): 0 = off.
  int iterations = 0;
  double initial_step_m = 0.02;
  double initial_step_rad = 0.02;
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
  uint64_t seed = 1;
  // Dead reckoning (OptimizerKind::kOdometry) starts here; the paper recalibrates
  // its odometry at M1.
  Pose2 initial_pose;
  bool record_swarm = false;  // fill LocalizationResult::swarm / convergence
};

// The paper's configuration: Table 1, FOV 44 deg (central 11 of 15 segments),
// 3.5 m usable range, the paper's magnitude check, equidistant wall points, plain
// Eq. (3), one hypothesis, no refinement, no early stopping.
LocalizerConfig paper_preset();
// psoloc's best measured configuration for the bundled workspace.
LocalizerConfig default_preset();

Result<AlmCheck> parse_alm_check(const std::string& name);
std::string to_string(AlmCheck check);

// Checks ranges (population >= 2, iterations >= 1, margins > 0, ...). The message
// names the field, e.g. "optimizer.pso.population is 0, must be >= 2".
Status validate(const LocalizerConfig& config);

}  // namespace psoloc
