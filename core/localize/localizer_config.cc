#include "core/localize/localizer_config.h"

#include <cmath>
#include <string>

namespace psoloc {

LocalizerConfig paper_preset() {
  LocalizerConfig config;  // Table 1 optimizer settings are the struct defaults
  config.alm.check = AlmCheck::kMagnitude;
  config.alm.hypotheses = 1;
  config.beams.central_beams = 11;  // FOV 44 deg of Pepper's 15 x 4 deg segments
  config.beams.max_usable_range_m = 3.5;
  config.fitness.truncate_m = 0.0;  // plain Eq. (3)
  config.distance.mode = DistanceMode::kEquidistantPoints;
  config.distance.point_spacing_m = 0.01;
  config.refinement.iterations = 0;
  config.optimizer.stopping.stall_iterations = 0;
  return config;
}

LocalizerConfig room_preset() {
  LocalizerConfig config;
  // A constricted (Clerc-Kennedy) ring-neighbourhood PSO: no global-best pull, so
  // separate basins survive to the end. On the bundled workspace it ends in the
  // true basin in ~96 % of single runs against ~64 % for Table 1's gbest mix
  // (and keeps it among its distinct minima in ~100 %); see docs/results.
  config.optimizer.pso.inertia = 0.7298;
  config.optimizer.pso.cognitive = 1.49618;
  config.optimizer.pso.social = 0.0;
  config.optimizer.pso.neighborhood = 1.49618;
  config.alm.check = AlmCheck::kSe2;
  // Checking a few distinct minima of the same swarm avoids most reruns.
  config.alm.hypotheses = 3;
  // Twin gate (alm_check.h): at P1 the truth scores ~0.018 m at +-5 % LIDAR noise
  // and ~0.036 m at +-10 %, its half-turn twin 0.057-0.068 m; 0.05 m lets the truth
  // through at once and holds the twin. With the minima pooled over the repeats,
  // 40 P1 trials: GA-ALM 45 % -> 5 % trapped, GEO-ALM 22.5 % -> 0 %. The cost: at
  // pcL 10 % a true pair is sometimes held too (sim grid 10/1: Q_e 1.45 -> 1.55).
  config.alm.pair_fitness_gate_m = 0.05;
  config.alm.gate_repeats = 3;
  config.alm.pool_hypotheses = true;
  // Reruns that keep failing the check (a map off by more than the margin) rarely
  // succeed after the fifth: at pcL/pcc 10 % Table 1's 20 raised the mean repeats
  // from 0.9 to 3.8 with the same errors (Q_e 5.62 -> 4.90).
  config.alm.max_repeats = 5;
  config.beams.max_beams_per_laser = 90;
  // Robust fitness: clutter costs at most 0.5 m per point instead of dominating.
  config.fitness.truncate_m = 0.5;
  config.distance.mode = DistanceMode::kDistanceField;
  config.refinement.iterations = 12;
  // Stop once the best fitness has gained < 0.1 mm in 15 iterations: the refinement
  // polishes the end point anyway. On the bundled room (20 seeds x 7 poses, pcL 1 %)
  // the errors and traps are unchanged while the compute per scan drops ~25 %, which
  // is what lets one 2-core server carry 100 robots at 6.25 Hz (docs/reliability.md).
  config.optimizer.stopping.stall_iterations = 15;
  config.optimizer.stopping.stall_tolerance = 1e-4;
  return config;
}

LocalizerConfig default_preset() {
  LocalizerConfig config = room_preset();
  // One default for a 4 x 3.2 m room and a 600 m^2 building alike (issue 10): an
  // Algorithm 4 pair is verified when its two scans agree with the odometry, and a
  // twin place's pair agrees exactly (twin rectangle, Pepper: 498 of 830 verified
  // poses wrong with room_preset()). A pose is LOCALIZED only when it dominates every
  // distinct minimum of a whole-map search by the evidence of several scans
  // (GlobalLocalizer, hypothesis_set.h); else AMBIGUOUS with the candidates.
  config.global.enabled = true;
  // A whole-building Algorithm 5 per scan would redo the global search; the
  // odometry moves < 0.3 m between scans, so search a window around it.
  config.tracking.window_m = 0.3;
  config.tracking.window_rad = 0.2;
  config.optimizer.pso.population = 40;
  config.optimizer.stopping.max_iterations = 30;
  config.optimizer.stopping.stall_iterations = 0;  // measured on real logs without it
  config.beams.max_beams_per_laser = 60;
  // Continuous tracking with a motion prior: every scan after the fix gets a pose,
  // and a corridor cannot slide the track off (full Intel: relation error 2.5 cm,
  // 0.35 deg at 100 % coverage, against 3.5 cm +- 28 cm with the per-scan Algorithm 5,
  // whose kLost restarts led to wrong fixes; see docs/results/real_tracking.md).
  config.tracking.continuous = true;
  config.tracking.prior_weight_m = 0.003;
  config.tracking.lost_fitness_m = 0.3;  // full Intel / aces tracks: 99.9 % below 0.15
  // ALM over a window (AlmConfig::window_scans): mit-csail, the odometry stalled for 4
  // scans and then jumped 0.85 m and 50 deg in one; the track had followed the scans
  // through the stall (6-9 deg a scan, each under the 15 deg margin) and then took the
  // jump as well: LOCALIZED 0.4 m and 25 deg off. Five scans, one second at 5 Hz.
  config.alm.window_scans = 5;
  // Failure detection: one background search costs ~17 ms of CPU on Intel (the
  // 300-particle swarm dominates, whatever the seed count): every 50 scans added
  // 0.35 ms per tracked scan (full Intel log, loaded machine); every 100 keeps
  // tracking near its 0.5 ms per scan budget.
  config.global.background_search_every_scans = 100;
  // Hybrid (global.tracker mcl): start the filter tight around the verified fix.
  config.mcl.initial_std_m = 0.1;
  config.mcl.initial_std_rad = 0.05;
  return config;
}

Result<AlmCheck> parse_alm_check(const std::string& name) {
  if (name == "se2") return AlmCheck::kSe2;
  if (name == "magnitude" || name == "paper") return AlmCheck::kMagnitude;
  return make_error("unknown ALM check '" + name + "' (expected se2 or magnitude)");
}

std::string to_string(AlmCheck check) { return check == AlmCheck::kSe2 ? "se2" : "magnitude"; }

}  // namespace psoloc
