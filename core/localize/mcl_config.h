#pragma once

// MclConfig: the Monte Carlo localization baseline (OptimizerKind::kMcl), with
// nav2_amcl's defaults (nav2 humble amcl parameters). Angles in radians here,
// degrees (`_deg`) in the YAML.

#include "core/common/result.h"
#include "core/localize/odometry_motion_model.h"

namespace psoloc {

struct MclConfig {
  int min_particles = 500;   // min_particles
  int max_particles = 2000;  // max_particles
  double kld_err = 0.05;     // pf_err: KLD bound on the sampling error
  double kld_z = 0.99;       // pf_z: used as the normal quantile, exactly as amcl's pf.c does
  // KLD histogram bins (amcl's pf_kdtree cell size): 0.5 m, 0.5 m, 10 deg.
  double bin_size_m = 0.5;
  double bin_size_rad = 0.17453292519943295;
  // Differential-drive odometry noise (Probabilistic Robotics Table 5.6; amcl's
  // "diff-corrected" model uses the alphas as variance weights): mcl.alpha1..4.
  OdometryNoise odometry_noise;
  // Filter updates only after this much motion (update_min_d / update_min_a).
  double update_min_d_m = 0.25;
  double update_min_a_rad = 0.2;
  int resample_interval = 1;  // resample every n filter updates
  // Augmented MCL (Probabilistic Robotics Table 8.3): random poses are injected
  // with probability max(0, 1 - w_fast / w_slow).
  double recovery_alpha_slow = 0.001;
  double recovery_alpha_fast = 0.1;
  // Likelihood-field sensor model (Table 6.3 as amcl implements it: p = 1 + sum pz^3).
  int max_beams = 60;
  double sigma_hit_m = 0.2;
  double z_hit = 0.5;
  double z_rand = 0.5;
  double likelihood_max_dist_m = 2.0;  // laser_likelihood_max_dist
  // true: start with particles uniform over the free space (global localization);
  // false: a Gaussian around LocalizerConfig::initial_pose with the std devs below
  // (amcl's initial_cov 0.25 m^2, 0.25 m^2, (pi/12)^2).
  bool global_localization = true;
  double initial_std_m = 0.5;
  double initial_std_rad = 0.2617993877991494;
  // Converged (kLocalized) when the weighted particle spread is below both: sqrt of
  // the trace of the position covariance, and the circular std of the heading.
  double converged_spread_m = 0.5;
  double converged_spread_rad = 0.3490658503988659;  // 20 deg

  bool operator==(const MclConfig&) const = default;
};

}  // namespace psoloc
