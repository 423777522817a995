#include "core/config/config_schema.h"

#include <charconv>
#include <cmath>
#include <limits>
#include <map>
#include <type_traits>

#include "core/common/close_matches.h"
#include "core/geometry/angle.h"

namespace psoloc {

namespace {

using C = LocalizerConfig;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kDeg = kPi / 180.0;

// Ranges, in SI.
constexpr ConfigRange any() { return {-kInf, kInf, false, false}; }
constexpr ConfigRange at_least(double min) { return {min, kInf, false, false}; }
constexpr ConfigRange above(double min) { return {min, kInf, true, false}; }
constexpr ConfigRange between(double min, double max) { return {min, max, false, false}; }

ConfigRow make_row(std::string key, ConfigType type, const std::string& unit, ConfigRange range,
                   std::string doc) {
  ConfigRow row;
  row.key = std::move(key);
  row.type = type;
  row.unit = unit;
  row.display_unit = unit;
  row.range = range;
  row.doc = std::move(doc);
  return row;
}

// `Ref` is a captureless lambda C& -> T& naming the field.
template <typename Ref>
ConfigRow number(std::string key, const std::string& unit, ConfigRange range, std::string doc,
                 Ref ref) {
  ConfigRow row = make_row(std::move(key), ConfigType::kNumber, unit, range, std::move(doc));
  row.get = [ref](const C& c) -> ConfigValue { return ref(const_cast<C&>(c)); };
  row.set = [ref, key = row.key](C& c, const ConfigValue& v) -> Status {
    if (const double* d = std::get_if<double>(&v)) {
      ref(c) = *d;
      return Status::Ok();
    }
    return make_error(key + ": expected a number");
  };
  return row;
}

// An angle: radians in the struct, degrees in YAML, on the wire and in the docs.
template <typename Ref>
ConfigRow degrees(std::string key, ConfigRange range_deg, std::string doc, Ref ref) {
  ConfigRow row = number(std::move(key), "rad", range_deg, std::move(doc), ref);
  row.display_unit = "deg";
  row.scale = kDeg;
  row.range.min *= kDeg;
  row.range.max *= kDeg;
  return row;
}

template <typename Ref>
ConfigRow integer(std::string key, const std::string& unit, ConfigRange range, std::string doc,
                  Ref ref) {
  ConfigRow row = make_row(std::move(key), ConfigType::kInteger, unit, range, std::move(doc));
  using T = std::remove_reference_t<decltype(ref(std::declval<C&>()))>;
  row.unsigned64 = std::is_same_v<T, uint64_t>;
  row.get = [ref](const C& c) -> ConfigValue {
    if constexpr (std::is_same_v<T, uint64_t>) {
      return ref(const_cast<C&>(c));
    } else {
      return static_cast<int64_t>(ref(const_cast<C&>(c)));
    }
  };
  row.set = [ref, key = row.key](C& c, const ConfigValue& v) -> Status {
    if constexpr (std::is_same_v<T, uint64_t>) {
      if (const uint64_t* u = std::get_if<uint64_t>(&v)) {
        ref(c) = *u;
        return Status::Ok();
      }
    }
    const int64_t* i = std::get_if<int64_t>(&v);
    if (i == nullptr) return make_error(key + ": expected an integer");
    using Limits = std::numeric_limits<T>;
    bool fits = *i >= 0 && static_cast<uint64_t>(*i) <= static_cast<uint64_t>(Limits::max());
    if constexpr (std::is_signed_v<T>) {
      fits = *i >= static_cast<int64_t>(Limits::min()) && *i <= static_cast<int64_t>(Limits::max());
    }
    if (!fits) return make_error(key + " is " + std::to_string(*i) + ", out of range");
    ref(c) = static_cast<T>(*i);
    return Status::Ok();
  };
  return row;
}

template <typename Ref>
ConfigRow flag(std::string key, std::string doc, Ref ref) {
  ConfigRow row = make_row(std::move(key), ConfigType::kFlag, "", any(), std::move(doc));
  row.get = [ref](const C& c) -> ConfigValue { return ref(const_cast<C&>(c)); };
  row.set = [ref, key = row.key](C& c, const ConfigValue& v) -> Status {
    if (const bool* b = std::get_if<bool>(&v)) {
      ref(c) = *b;
      return Status::Ok();
    }
    return make_error(key + ": expected true or false");
  };
  return row;
}

// An enum: the names are the enum's own to_string / parse functions.
template <typename E, typename Ref>
ConfigRow choice(std::string key, std::vector<E> values, Result<E> (*parse)(const std::string&),
                 std::string doc, Ref ref) {
  ConfigRow row = make_row(std::move(key), ConfigType::kChoice, "", any(), std::move(doc));
  for (E e : values) row.choices.push_back(to_string(e));
  row.get = [ref](const C& c) -> ConfigValue { return to_string(ref(const_cast<C&>(c))); };
  row.set = [ref, parse, key = row.key](C& c, const ConfigValue& v) -> Status {
    const std::string* name = std::get_if<std::string>(&v);
    if (name == nullptr) return make_error(key + ": expected a name");
    Result<E> e = parse(*name);
    if (!e.ok()) return make_error(key + ": " + e.error());
    ref(c) = *e;
    return Status::Ok();
  };
  return row;
}

std::vector<ConfigRow> make_schema() {
  const ConfigRange population = between(2, 100'000);
  const ConfigRange unit_interval = between(0, 1);
  std::vector<ConfigRow> rows = {
      // Session.
      integer(
          "seed", "", at_least(0), "random seed: same seed, same poses",
          [](C & c) -> auto& { return c.seed; }),
      flag(
          "record_swarm", "record the swarm and convergence per scan (local runs only)",
          [](C & c) -> auto& { return c.record_swarm; }),
      number(
          "initial_pose.x_m", "m", any(), "start pose x (map frame) for odometry and tracking",
          [](C & c) -> auto& { return c.initial_pose.x; }),
      number(
          "initial_pose.y_m", "m", any(), "start pose y (map frame)",
          [](C & c) -> auto& { return c.initial_pose.y; }),
      degrees(
          "initial_pose.theta_deg", any(), "start heading (map frame)",
          [](C & c) -> auto& { return c.initial_pose.theta; }),
      // Optimizer.
      choice(
          "optimizer.kind",
          {OptimizerKind::kPso, OptimizerKind::kGa, OptimizerKind::kGeo, OptimizerKind::kOdometry,
           OptimizerKind::kMcl},
          parse_optimizer_kind, "the search: PSO (Algorithm 1), GA, GEO, odometry or MCL",
          [](C & c) -> auto& { return c.optimizer.kind; }),
      integer(
          "optimizer.iterations", "", between(1, 100'000), "Ni: iterations per search",
          [](C & c) -> auto& { return c.optimizer.stopping.max_iterations; }),
      integer(
          "optimizer.early_stop_iterations", "", at_least(0),
          "stop after this many iterations without improvement (0 = never)",
          [](C & c) -> auto& { return c.optimizer.stopping.stall_iterations; }),
      number(
          "optimizer.early_stop_tolerance", "m", at_least(0),
          "an improvement of the best fitness below this counts as none",
          [](C & c) -> auto& { return c.optimizer.stopping.stall_tolerance; }),
      integer(
          "optimizer.pso.population", "", population, "NP: particles",
          [](C & c) -> auto& { return c.optimizer.pso.population; }),
      number(
          "optimizer.pso.inertia", "", at_least(0), "c0: inertia weight",
          [](C & c) -> auto& { return c.optimizer.pso.inertia; }),
      number(
          "optimizer.pso.cognitive", "", at_least(0), "c1: pull towards the personal best",
          [](C & c) -> auto& { return c.optimizer.pso.cognitive; }),
      number(
          "optimizer.pso.social", "", at_least(0), "c2: pull towards the global best",
          [](C & c) -> auto& { return c.optimizer.pso.social; }),
      number(
          "optimizer.pso.neighborhood", "", at_least(0),
          "c3: pull towards the ring-neighbourhood best",
          [](C & c) -> auto& { return c.optimizer.pso.neighborhood; }),
      integer(
          "optimizer.pso.neighborhood_radius", "", at_least(0),
          "ring neighbourhood: particles i-r .. i+r",
          [](C & c) -> auto& { return c.optimizer.pso.neighborhood_radius; }),
      number(
          "optimizer.pso.max_velocity_fraction", "", {0, 1, true, false},
          "velocity clamp per dimension, fraction of the box width",
          [](C & c) -> auto& { return c.optimizer.pso.max_velocity_fraction; }),
      integer(
          "optimizer.ga.population", "", population, "NP: chromosomes",
          [](C & c) -> auto& { return c.optimizer.ga.population; }),
      integer(
          "optimizer.ga.bits_per_gene", "", between(1, 32),
          "binary encoding width of each dimension",
          [](C & c) -> auto& { return c.optimizer.ga.bits_per_gene; }),
      number(
          "optimizer.ga.crossover_rate", "", unit_interval, "pc: crossover probability",
          [](C & c) -> auto& { return c.optimizer.ga.crossover_rate; }),
      integer(
          "optimizer.ga.elites", "", at_least(0), "E: best chromosomes kept (< population)",
          [](C & c) -> auto& { return c.optimizer.ga.elites; }),
      number(
          "optimizer.ga.initial_mutation_rate", "", unit_interval, "pm: initial bit-flip rate",
          [](C & c) -> auto& { return c.optimizer.ga.initial_mutation_rate; }),
      number(
          "optimizer.ga.mutation_factor", "", at_least(1), "Fm of Eq. (1)",
          [](C & c) -> auto& { return c.optimizer.ga.mutation_factor; }),
      number(
          "optimizer.ga.min_mutation_rate", "", unit_interval, "lower bound of the rate",
          [](C & c) -> auto& { return c.optimizer.ga.min_mutation_rate; }),
      number(
          "optimizer.ga.max_mutation_rate", "", unit_interval,
          "upper bound of the rate (>= min_mutation_rate)",
          [](C & c) -> auto& { return c.optimizer.ga.max_mutation_rate; }),
      flag(
          "optimizer.ga.gray_code", "genes in reflected Gray code instead of plain binary",
          [](C & c) -> auto& { return c.optimizer.ga.gray_code; }),
      integer(
          "optimizer.geo.population", "", population, "NP: eagles",
          [](C & c) -> auto& { return c.optimizer.geo.population; }),
      number(
          "optimizer.geo.attack_propensity_initial", "", at_least(0), "pa at the first iteration",
          [](C & c) -> auto& { return c.optimizer.geo.attack_propensity_initial; }),
      number(
          "optimizer.geo.attack_propensity_final", "", at_least(0), "pa at the last iteration",
          [](C & c) -> auto& { return c.optimizer.geo.attack_propensity_final; }),
      number(
          "optimizer.geo.cruise_propensity_initial", "", at_least(0), "pc at the first iteration",
          [](C & c) -> auto& { return c.optimizer.geo.cruise_propensity_initial; }),
      number(
          "optimizer.geo.cruise_propensity_final", "", at_least(0), "pc at the last iteration",
          [](C & c) -> auto& { return c.optimizer.geo.cruise_propensity_final; }),
      // ALM integrity check.
      flag(
          "alm.enabled", "check every pose against the odometry (off = vanilla optimizer)",
          [](C & c) -> auto& { return c.alm.enabled; }),
      choice(
          "alm.check", {AlmCheck::kSe2, AlmCheck::kMagnitude}, parse_alm_check,
          "se2: relative motion in SE(2); magnitude: the paper's |dp| and |dw| form",
          [](C & c) -> auto& { return c.alm.check; }),
      number(
          "alm.max_translation_error_m", "m", above(0),
          "largest translation disagreement with the odometry",
          [](C & c) -> auto& { return c.alm.max_translation_error_m; }),
      degrees(
          "alm.max_rotation_error_deg", above(0), "largest rotation disagreement with the odometry",
          [](C & c) -> auto& { return c.alm.max_rotation_error_rad; }),
      integer(
          "alm.max_repeats", "", between(0, 1000), "reruns per scan before UNVERIFIED",
          [](C & c) -> auto& { return c.alm.max_repeats; }),
      integer(
          "alm.lost_after_unverified", "scans", at_least(1),
          "consecutive unverified scans before LOST",
          [](C & c) -> auto& { return c.alm.lost_after_unverified; }),
      integer(
          "alm.window_scans", "scans", between(0, 1000),
          "continuous tracking: also check the motion over this many scans (0 = off)",
          [](C & c) -> auto& { return c.alm.window_scans; }),
      number(
          "alm.min_pair_translation_m", "m", at_least(0),
          "odometry travel before a verification pair is formed",
          [](C & c) -> auto& { return c.alm.min_pair_translation_m; }),
      degrees(
          "alm.min_pair_rotation_deg", at_least(0),
          "odometry turn before a pair is formed (alternative to the travel)",
          [](C & c) -> auto& { return c.alm.min_pair_rotation_rad; }),
      integer(
          "alm.hypotheses", "", between(1, 64),
          "distinct minima of one swarm checked before a rerun (1 = the paper)",
          [](C & c) -> auto& { return c.alm.hypotheses; }),
      number(
          "alm.hypothesis_separation_m", "m", at_least(0),
          "minima closer than this (and the angle) are one hypothesis",
          [](C & c) -> auto& { return c.alm.hypothesis_separation_m; }),
      degrees(
          "alm.hypothesis_separation_deg", at_least(0), "angular part of the separation",
          [](C & c) -> auto& { return c.alm.hypothesis_separation_rad; }),
      number(
          "alm.hypothesis_fitness_margin_m", "m", at_least(0),
          "candidates must fit within this of the run's best",
          [](C & c) -> auto& { return c.alm.hypothesis_fitness_margin_m; }),
      number(
          "alm.pair_fitness_gate_m", "m", at_least(0),
          "twin gate: a consistent pair fitting worse is searched again (0 = off)",
          [](C & c) -> auto& { return c.alm.pair_fitness_gate_m; }),
      integer(
          "alm.gate_repeats", "", between(0, 1000), "extra pair searches while gated",
          [](C & c) -> auto& { return c.alm.gate_repeats; }),
      flag(
          "alm.pool_hypotheses", "keep the minima of earlier repeats as candidates",
          [](C & c) -> auto& { return c.alm.pool_hypotheses; }),
      integer(
          "alm.pool_capacity", "", between(1, 1024), "pooled minima per scan",
          [](C & c) -> auto& { return c.alm.pool_capacity; }),
      // Tracking.
      number(
          "tracking.window_m", "m", at_least(0),
          "Algorithm 5 searches +- this around the odometry (0 = whole map)",
          [](C & c) -> auto& { return c.tracking.window_m; }),
      degrees(
          "tracking.window_deg", at_least(0), "angular half-width of the window",
          [](C & c) -> auto& { return c.tracking.window_rad; }),
      flag(
          "tracking.continuous", "every scan after the fix gets a pose",
          [](C & c) -> auto& { return c.tracking.continuous; }),
      integer(
          "tracking.lost_after_reanchors", "", at_least(0),
          "re-anchors without a verification before LOST",
          [](C & c) -> auto& { return c.tracking.lost_after_reanchors; }),
      number(
          "tracking.lost_fitness_m", "m", at_least(0),
          "Eq. (3) above this never verifies and gives LOST (0 = no limit)",
          [](C & c) -> auto& { return c.tracking.lost_fitness_m; }),
      integer(
          "tracking.max_repeats", "", between(0, 1000), "continuous: reruns per scan",
          [](C & c) -> auto& { return c.tracking.max_repeats; }),
      number(
          "tracking.prior_weight_m", "m", at_least(0),
          "weight of the motion prior in the tracking objective (0 = off)",
          [](C & c) -> auto& { return c.tracking.prior_weight_m; }),
      number(
          "tracking.prior_sigma_m", "m", above(0), "motion prior translation std dev",
          [](C & c) -> auto& { return c.tracking.prior_sigma_m; }),
      degrees(
          "tracking.prior_sigma_deg", above(0), "motion prior rotation std dev",
          [](C & c) -> auto& { return c.tracking.prior_sigma_rad; }),
      flag(
          "tracking.start_from_initial_pose", "initial_pose counts as verified (no global search)",
          [](C & c) -> auto& { return c.tracking.start_from_initial_pose; }),
      // Refinement.
      integer(
          "refinement.iterations", "", between(0, 10'000),
          "pattern-search steps on the optimizer's best (0 = off)",
          [](C & c) -> auto& { return c.refinement.iterations; }),
      number(
          "refinement.initial_step_m", "m", at_least(0), "first translation step",
          [](C & c) -> auto& { return c.refinement.initial_step_m; }),
      degrees(
          "refinement.initial_step_deg", at_least(0), "first rotation step",
          [](C & c) -> auto& { return c.refinement.initial_step_rad; }),
      // Beams.
      integer(
          "beams.central_beams", "", at_least(0), "keep the central k beams per laser (0 = all)",
          [](C & c) -> auto& { return c.beams.central_beams; }),
      number(
          "beams.max_usable_range_m", "m", at_least(0),
          "readings at or beyond this are not used (0 = no limit)",
          [](C & c) -> auto& { return c.beams.max_usable_range_m; }),
      integer(
          "beams.max_beams_per_laser", "", at_least(0),
          "subsample each laser to at most this many beams (0 = all)",
          [](C & c) -> auto& { return c.beams.max_beams_per_laser; }),
      // Fitness and distance.
      number(
          "fitness.truncate_m", "m", at_least(0),
          "each distance counts at most this much (0 = the paper's plain mean, Eq. 3)",
          [](C & c) -> auto& { return c.fitness.truncate_m; }),
      number(
          "fitness.outside_penalty_m", "m", at_least(0),
          "added to the fitness of a pose outside the search space",
          [](C & c) -> auto& { return c.fitness.outside_penalty_m; }),
      choice(
          "distance.mode",
          {DistanceMode::kDistanceField, DistanceMode::kExactSegments,
           DistanceMode::kEquidistantPoints},
          parse_distance_mode, "nearest-wall distance: field, exact segments or Eq. (2) points",
          [](C & c) -> auto& { return c.distance.mode; }),
      number(
          "distance.point_spacing_m", "m", above(0), "equidistant points: their spacing",
          [](C & c) -> auto& { return c.distance.point_spacing_m; }),
      number(
          "distance.field_resolution_m", "m", above(0), "distance field: grid spacing",
          [](C & c) -> auto& { return c.distance.field_resolution_m; }),
      number(
          "distance.field_margin_m", "m", at_least(0), "distance field: extent past the walls",
          [](C & c) -> auto& { return c.distance.field_margin_m; }),
      // MCL baseline.
      integer(
          "mcl.min_particles", "", between(1, 1'000'000), "min_particles",
          [](C & c) -> auto& { return c.mcl.min_particles; }),
      integer(
          "mcl.max_particles", "", between(1, 1'000'000), "max_particles (>= min_particles)",
          [](C & c) -> auto& { return c.mcl.max_particles; }),
      integer(
          "mcl.resample_interval", "", at_least(1), "resample every n filter updates",
          [](C & c) -> auto& { return c.mcl.resample_interval; }),
      integer(
          "mcl.max_beams", "", at_least(1), "beams per scan in the sensor model",
          [](C & c) -> auto& { return c.mcl.max_beams; }),
      number(
          "mcl.kld_err", "", above(0), "pf_err: KLD bound on the sampling error",
          [](C & c) -> auto& { return c.mcl.kld_err; }),
      number(
          "mcl.kld_z", "", above(0), "pf_z: normal quantile of the KLD bound",
          [](C & c) -> auto& { return c.mcl.kld_z; }),
      number(
          "mcl.bin_size_m", "m", above(0), "KLD histogram cell",
          [](C & c) -> auto& { return c.mcl.bin_size_m; }),
      degrees(
          "mcl.bin_size_deg", above(0), "KLD histogram cell, heading",
          [](C & c) -> auto& { return c.mcl.bin_size_rad; }),
      number(
          "mcl.alpha1", "", at_least(0),
          "rotation noise from rotation (alpha1-4: the odometry noise of MCL, of the odometry "
          "covariance and of the global fix's fusion)",
          [](C & c) -> auto& { return c.mcl.odometry_noise.alpha1; }),
      number(
          "mcl.alpha2", "", at_least(0), "rotation noise from translation",
          [](C & c) -> auto& { return c.mcl.odometry_noise.alpha2; }),
      number(
          "mcl.alpha3", "", at_least(0), "translation noise from translation",
          [](C & c) -> auto& { return c.mcl.odometry_noise.alpha3; }),
      number(
          "mcl.alpha4", "", at_least(0), "translation noise from rotation",
          [](C & c) -> auto& { return c.mcl.odometry_noise.alpha4; }),
      number(
          "mcl.update_min_d_m", "m", at_least(0), "update_min_d: travel between updates",
          [](C & c) -> auto& { return c.mcl.update_min_d_m; }),
      degrees(
          "mcl.update_min_a_deg", at_least(0), "update_min_a: turn between updates",
          [](C & c) -> auto& { return c.mcl.update_min_a_rad; }),
      number(
          "mcl.recovery_alpha_slow", "", unit_interval, "slow average of the likelihood",
          [](C & c) -> auto& { return c.mcl.recovery_alpha_slow; }),
      number(
          "mcl.recovery_alpha_fast", "", unit_interval, "fast average of the likelihood",
          [](C & c) -> auto& { return c.mcl.recovery_alpha_fast; }),
      number(
          "mcl.sigma_hit_m", "m", above(0), "likelihood-field std dev",
          [](C & c) -> auto& { return c.mcl.sigma_hit_m; }),
      number(
          "mcl.z_hit", "", at_least(0), "weight of the hit model",
          [](C & c) -> auto& { return c.mcl.z_hit; }),
      number(
          "mcl.z_rand", "", at_least(0), "weight of the random model (z_hit + z_rand > 0)",
          [](C & c) -> auto& { return c.mcl.z_rand; }),
      number(
          "mcl.likelihood_max_dist_m", "m", above(0), "laser_likelihood_max_dist",
          [](C & c) -> auto& { return c.mcl.likelihood_max_dist_m; }),
      flag(
          "mcl.global_localization",
          "start uniform over the free space (false: Gaussian around initial_pose)",
          [](C & c) -> auto& { return c.mcl.global_localization; }),
      number(
          "mcl.initial_std_m", "m", at_least(0), "initial Gaussian std dev",
          [](C & c) -> auto& { return c.mcl.initial_std_m; }),
      degrees(
          "mcl.initial_std_deg", at_least(0), "initial Gaussian heading std dev",
          [](C & c) -> auto& { return c.mcl.initial_std_rad; }),
      number(
          "mcl.converged_spread_m", "m", above(0), "LOCALIZED below this particle spread",
          [](C & c) -> auto& { return c.mcl.converged_spread_m; }),
      degrees(
          "mcl.converged_spread_deg", above(0), "LOCALIZED below this heading spread",
          [](C & c) -> auto& { return c.mcl.converged_spread_rad; }),
      // Building-scale global search.
      flag(
          "global.enabled", "building-scale global search (free-space seeds, hypotheses)",
          [](C & c) -> auto& { return c.global.enabled; }),
      choice(
          "global.tracker", {GlobalTracker::kAlm, GlobalTracker::kMcl}, parse_global_tracker,
          "after the fix: alm (Algorithm 5) or mcl (hybrid)",
          [](C & c) -> auto& { return c.global.tracker; }),
      integer(
          "global.seed_samples", "", between(1, 10'000'000),
          "random free-space poses scored per search",
          [](C & c) -> auto& { return c.global.seed_samples; }),
      integer(
          "global.seeds", "", between(1, 100'000),
          "best distinct seeds kept (<= seed_samples; x copies_per_seed <= 100000)",
          [](C & c) -> auto& { return c.global.seeds; }),
      integer(
          "global.copies_per_seed", "", between(1, 100), "swarm particles per seed",
          [](C & c) -> auto& { return c.global.copies_per_seed; }),
      number(
          "global.seed_jitter_m", "m", at_least(0), "seed copies' translation jitter",
          [](C & c) -> auto& { return c.global.seed_jitter_m; }),
      degrees(
          "global.seed_jitter_deg", at_least(0), "seed copies' heading jitter",
          [](C & c) -> auto& { return c.global.seed_jitter_rad; }),
      integer(
          "global.iterations", "", between(0, 10'000), "PSO iterations per search",
          [](C & c) -> auto& { return c.global.iterations; }),
      number(
          "global.max_velocity_m", "m", above(0),
          "PSO velocity clamp per iteration along the map's longer side",
          [](C & c) -> auto& { return c.global.max_velocity_m; }),
      integer(
          "global.beams", "", at_least(0), "beams per laser in the search fitness",
          [](C & c) -> auto& { return c.global.beams; }),
      number(
          "global.search_truncate_m", "m", at_least(0), "robust-fitness cap during the search",
          [](C & c) -> auto& { return c.global.search_truncate_m; }),
      integer(
          "global.search_every_scans", "scans", at_least(1), "a fresh global search every n scans",
          [](C & c) -> auto& { return c.global.search_every_scans; }),
      integer(
          "global.new_hypotheses_per_search", "", at_least(1),
          "distinct minima of a search that join the tracked set",
          [](C & c) -> auto& { return c.global.new_hypotheses_per_search; }),
      number(
          "global.separation_m", "m", above(0), "hypotheses closer than this are one",
          [](C & c) -> auto& { return c.global.separation_m; }),
      degrees(
          "global.separation_deg", above(0), "angular part of the separation",
          [](C & c) -> auto& { return c.global.separation_rad; }),
      integer(
          "global.max_hypotheses", "", between(1, 10'000), "tracked hypotheses at most",
          [](C & c) -> auto& { return c.global.max_hypotheses; }),
      integer(
          "global.refine_iterations", "", between(0, 10'000),
          "pattern search per hypothesis per scan",
          [](C & c) -> auto& { return c.global.refine_iterations; }),
      number(
          "global.evidence_floor_m", "m", above(0), "fits below this are equally good",
          [](C & c) -> auto& { return c.global.evidence_floor_m; }),
      number(
          "global.evidence_beams", "", above(0), "independent residuals one scan is worth",
          [](C & c) -> auto& { return c.global.evidence_beams; }),
      integer(
          "global.evidence_min_scans", "scans", between(1, 1000),
          "independent observations one verdict needs at least",
          [](C & c) -> auto& { return c.global.evidence_min_scans; }),
      integer(
          "global.evidence_window_scans", "scans", between(1, 100'000),
          "evidence forgetting window",
          [](C & c) -> auto& { return c.global.evidence_window_scans; }),
      number(
          "global.novelty_cell_m", "m", above(0),
          "a viewpoint this far from every recent one is a new observation",
          [](C & c) -> auto& { return c.global.novelty_cell_m; }),
      number(
          "global.dominance_nats", "nats", above(0), "lead over every other for a fix",
          [](C & c) -> auto& { return c.global.dominance_nats; }),
      number(
          "global.drop_nats", "nats", above(0),
          "dropped this far behind the best (>= dominance_nats)",
          [](C & c) -> auto& { return c.global.drop_nats; }),
      integer(
          "global.min_searches", "", at_least(0),
          "global searches the best survived after the one that found it",
          [](C & c) -> auto& { return c.global.min_searches; }),
      number(
          "global.max_fix_fitness_m", "m", above(0), "Eq. (3) of the fix at most",
          [](C & c) -> auto& { return c.global.max_fix_fitness_m; }),
      number(
          "global.max_fix_through_wall_share", "", between(0, 1),
          "share of the fix's beams that may cross a mapped wall",
          [](C & c) -> auto& { return c.global.max_fix_through_wall_share; }),
      integer(
          "global.background_search_every_scans", "scans", at_least(1),
          "while tracking: a failure-detection search every n scans",
          [](C & c) -> auto& { return c.global.background_search_every_scans; }),
      integer(
          "global.background_seed_samples", "", between(0, 10'000'000),
          "seeds of that search (0 = no failure detection)",
          [](C & c) -> auto& { return c.global.background_seed_samples; }),
  };
  for (ConfigRow& row : rows) {
    if (row.key == "record_swarm") row.travels = false;  // a server never records swarms
  }
  return rows;
}

}  // namespace

std::string to_string(ConfigType type) {
  switch (type) {
    case ConfigType::kNumber:
      return "number";
    case ConfigType::kInteger:
      return "integer";
    case ConfigType::kFlag:
      return "flag";
    case ConfigType::kChoice:
      return "choice";
  }
  return "unknown";
}

const std::vector<ConfigRow>& config_schema() {
  static const std::vector<ConfigRow> rows = make_schema();
  return rows;
}

const ConfigRow* find_config_row(std::string_view key) {
  static const std::map<std::string, const ConfigRow*, std::less<>> index = [] {
    std::map<std::string, const ConfigRow*, std::less<>> m;
    for (const ConfigRow& row : config_schema()) m.emplace(row.key, &row);
    return m;
  }();
  const auto it = index.find(key);
  return it == index.end() ? nullptr : it->second;
}

std::string config_key_suggestions(std::string_view key) {
  std::vector<std::string> keys;
  keys.reserve(config_schema().size());
  for (const ConfigRow& row : config_schema()) keys.push_back(row.key);
  return did_you_mean(close_matches(key, keys));
}

std::string format_number(double value) {
  // Whole numbers as integers ("100000", not the shortest form "1e+05").
  constexpr double kExactIntegers = 9007199254740992.0;  // 2^53
  if (value == std::trunc(value) && std::abs(value) < kExactIntegers && value != 0.0) {
    return std::to_string(static_cast<int64_t>(value));
  }
  char buffer[64];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  return ec == std::errc() ? std::string(buffer, end) : std::to_string(value);
}

double from_display(const ConfigRow& row, double display) {
  return row.scale == 1.0 ? display : display * row.scale;
}

double to_display(const ConfigRow& row, double si) {
  if (row.scale == 1.0 || !std::isfinite(si)) return si;
  // si / scale need not map back to si; its neighbours within a few ulps do when
  // si came from a display value. Prefer the shortest decimal among them.
  const double guess = si / row.scale;
  double best = guess;
  size_t best_length = std::numeric_limits<size_t>::max();
  double down = guess;
  double up = guess;
  for (int step = 0; step <= 4; ++step) {
    for (const double candidate : {down, up}) {
      if (from_display(row, candidate) != si) continue;
      const size_t length = format_number(candidate).size();
      if (length < best_length) {
        best = candidate;
        best_length = length;
      }
    }
    down = std::nextafter(down, -kInf);
    up = std::nextafter(up, kInf);
  }
  return best;
}

ConfigValue to_display(const ConfigRow& row, const ConfigValue& si) {
  if (const double* d = std::get_if<double>(&si)) return to_display(row, *d);
  return si;
}

ConfigValue from_display(const ConfigRow& row, const ConfigValue& display) {
  if (const double* d = std::get_if<double>(&display)) return from_display(row, *d);
  return display;
}

std::string format_value(const ConfigValue& value) {
  if (const double* d = std::get_if<double>(&value)) return format_number(*d);
  if (const int64_t* i = std::get_if<int64_t>(&value)) return std::to_string(*i);
  if (const uint64_t* u = std::get_if<uint64_t>(&value)) return std::to_string(*u);
  if (const bool* b = std::get_if<bool>(&value)) return *b ? "true" : "false";
  return std::get<std::string>(value);
}

}  // namespace psoloc
