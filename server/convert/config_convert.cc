#include "server/convert/config_convert.h"

#include <climits>
#include <string>

#include "server/convert/field_check.h"
#include "server/convert/pose_convert.h"

namespace psoloc {

using convert::check_finite;
using convert::format_number;

v1::OptimizerKind to_proto(OptimizerKind kind) {
  switch (kind) {
    case OptimizerKind::kPso:
      return v1::OPTIMIZER_PSO;
    case OptimizerKind::kGa:
      return v1::OPTIMIZER_GA;
    case OptimizerKind::kGeo:
      return v1::OPTIMIZER_GEO;
    case OptimizerKind::kOdometry:
      return v1::OPTIMIZER_ODOMETRY;
    case OptimizerKind::kMcl:
      return v1::OPTIMIZER_MCL;
  }
  return v1::OPTIMIZER_UNSPECIFIED;
}

v1::DistanceMode to_proto(DistanceMode mode) {
  switch (mode) {
    case DistanceMode::kDistanceField:
      return v1::DISTANCE_FIELD;
    case DistanceMode::kExactSegments:
      return v1::DISTANCE_EXACT_SEGMENTS;
    case DistanceMode::kEquidistantPoints:
      return v1::DISTANCE_EQUIDISTANT_POINTS;
  }
  return v1::DISTANCE_UNSPECIFIED;
}

v1::GlobalTracker to_proto(GlobalTracker tracker) {
  switch (tracker) {
    case GlobalTracker::kAlm:
      return v1::GLOBAL_TRACKER_ALM;
    case GlobalTracker::kMcl:
      return v1::GLOBAL_TRACKER_MCL;
  }
  return v1::GLOBAL_TRACKER_UNSPECIFIED;
}

v1::AlmCheck to_proto(AlmCheck check) {
  switch (check) {
    case AlmCheck::kSe2:
      return v1::ALM_CHECK_SE2;
    case AlmCheck::kMagnitude:
      return v1::ALM_CHECK_MAGNITUDE;
  }
  return v1::ALM_CHECK_UNSPECIFIED;
}

namespace {

int selected_population(const OptimizerConfig& optimizer) {
  switch (optimizer.kind) {
    case OptimizerKind::kGa:
      return optimizer.ga.population;
    case OptimizerKind::kGeo:
      return optimizer.geo.population;
    case OptimizerKind::kPso:
    case OptimizerKind::kOdometry:
    case OptimizerKind::kMcl:
      break;
  }
  return optimizer.pso.population;
}

uint32_t to_u32(int value) { return value < 0 ? 0U : static_cast<uint32_t>(value); }

// Applies proto fields onto a LocalizerConfig, collecting the first error.
class Overrider {
 public:
  // A plain double: non-zero overrides.
  void plain(double value, const char* name, double* target) {
    if (!check(value, name)) return;
    if (value != 0.0) *target = value;
  }
  // A plain count: non-zero overrides.
  void plain(uint32_t value, const char* name, int* target) {
    if (value == 0 || !fits(value, name)) return;
    *target = static_cast<int>(value);
  }
  // An `optional` field: presence overrides, even with 0.
  void present(bool has, double value, const char* name, double* target) {
    if (has && check(value, name)) *target = value;
  }
  void present(bool has, uint32_t value, const char* name, int* target) {
    if (has && fits(value, name)) *target = static_cast<int>(value);
  }
  void present(bool has, bool value, bool* target) {
    if (has) *target = value;
  }
  void fail(std::string message) {
    if (error_.empty()) error_ = std::move(message);
  }
  const std::string& error() const { return error_; }

 private:
  bool check(double value, const char* name) {
    Status s = check_finite(value, std::string("config.") + name);
    if (!s.ok()) fail(s.error());
    return s.ok();
  }
  bool fits(uint32_t value, const char* name) {
    if (value <= static_cast<uint32_t>(INT_MAX)) return true;
    fail(std::string("config.") + name + " is " + std::to_string(value) +
         ", must be <= " + std::to_string(INT_MAX));
    return false;
  }
  std::string error_;
};

v1::SessionConfig::Tracking tracking_to_proto(const TrackingConfig& t) {
  v1::SessionConfig::Tracking p;
  p.set_continuous(t.continuous);
  p.set_lost_after_reanchors(to_u32(t.lost_after_reanchors));
  p.set_lost_fitness(t.lost_fitness_m);
  p.set_max_repeats(to_u32(t.max_repeats));
  p.set_prior_weight(t.prior_weight_m);
  p.set_prior_sigma(t.prior_sigma_m);
  p.set_prior_sigma_rotation(t.prior_sigma_rad);
  p.set_start_from_initial_pose(t.start_from_initial_pose);
  return p;
}

void tracking_from_proto(const v1::SessionConfig::Tracking& p, Overrider& o, TrackingConfig& t) {
  o.present(p.has_continuous(), p.continuous(), &t.continuous);
  o.present(p.has_lost_after_reanchors(), p.lost_after_reanchors(), "tracking.lost_after_reanchors",
            &t.lost_after_reanchors);
  o.present(p.has_lost_fitness(), p.lost_fitness(), "tracking.lost_fitness", &t.lost_fitness_m);
  o.present(p.has_max_repeats(), p.max_repeats(), "tracking.max_repeats", &t.max_repeats);
  o.present(p.has_prior_weight(), p.prior_weight(), "tracking.prior_weight", &t.prior_weight_m);
  o.present(p.has_prior_sigma(), p.prior_sigma(), "tracking.prior_sigma", &t.prior_sigma_m);
  o.present(p.has_prior_sigma_rotation(), p.prior_sigma_rotation(), "tracking.prior_sigma_rotation",
            &t.prior_sigma_rad);
  o.present(p.has_start_from_initial_pose(), p.start_from_initial_pose(),
            &t.start_from_initial_pose);
}

v1::SessionConfig::GlobalSearch global_to_proto(const GlobalSearchConfig& g) {
  v1::SessionConfig::GlobalSearch p;
  p.set_enabled(g.enabled);
  p.set_tracker(to_proto(g.tracker));
  p.set_seed_samples(to_u32(g.seed_samples));
  p.set_seeds(to_u32(g.seeds));
  p.set_copies_per_seed(to_u32(g.copies_per_seed));
  p.set_seed_jitter(g.seed_jitter_m);
  p.set_seed_jitter_rotation(g.seed_jitter_rad);
  p.set_iterations(to_u32(g.iterations));
  p.set_max_velocity(g.max_velocity_m);
  p.set_beams(to_u32(g.beams));
  p.set_search_truncate(g.search_truncate_m);
  p.set_search_every_scans(to_u32(g.search_every_scans));
  p.set_new_hypotheses_per_search(to_u32(g.new_hypotheses_per_search));
  p.set_separation(g.separation_m);
  p.set_separation_rotation(g.separation_rad);
  p.set_max_hypotheses(to_u32(g.max_hypotheses));
  p.set_refine_iterations(to_u32(g.refine_iterations));
  p.set_min_scans(to_u32(g.min_scans));
  p.set_min_travel(g.min_travel_m);
  p.set_min_rotation(g.min_rotation_rad);
  p.set_min_searches(to_u32(g.min_searches));
  p.set_max_fix_fitness(g.max_fix_fitness_m);
  p.set_evidence_floor(g.evidence_floor_m);
  p.set_evidence_beams(g.evidence_beams);
  p.set_evidence_min_scans(to_u32(g.evidence_min_scans));
  p.set_evidence_window_scans(to_u32(g.evidence_window_scans));
  p.set_dominance_nats(g.dominance_nats);
  p.set_drop_nats(g.drop_nats);
  p.set_background_search_every_scans(to_u32(g.background_search_every_scans));
  p.set_background_seed_samples(to_u32(g.background_seed_samples));
  return p;
}

void global_from_proto(const v1::SessionConfig::GlobalSearch& p, Overrider& o,
                       GlobalSearchConfig& g) {
  o.present(p.has_enabled(), p.enabled(), &g.enabled);
  switch (p.tracker()) {
    case v1::GLOBAL_TRACKER_UNSPECIFIED:
      break;
    case v1::GLOBAL_TRACKER_ALM:
      g.tracker = GlobalTracker::kAlm;
      break;
    case v1::GLOBAL_TRACKER_MCL:
      g.tracker = GlobalTracker::kMcl;
      break;
    default:
      o.fail("config.global.tracker is " + std::to_string(p.tracker()) +
             ", not a known GlobalTracker");
  }
  o.present(p.has_seed_samples(), p.seed_samples(), "global.seed_samples", &g.seed_samples);
  o.present(p.has_seeds(), p.seeds(), "global.seeds", &g.seeds);
  o.present(p.has_copies_per_seed(), p.copies_per_seed(), "global.copies_per_seed",
            &g.copies_per_seed);
  o.present(p.has_seed_jitter(), p.seed_jitter(), "global.seed_jitter", &g.seed_jitter_m);
  o.present(p.has_seed_jitter_rotation(), p.seed_jitter_rotation(), "global.seed_jitter_rotation",
            &g.seed_jitter_rad);
  o.present(p.has_iterations(), p.iterations(), "global.iterations", &g.iterations);
  o.present(p.has_max_velocity(), p.max_velocity(), "global.max_velocity", &g.max_velocity_m);
  o.present(p.has_beams(), p.beams(), "global.beams", &g.beams);
  o.present(p.has_search_truncate(), p.search_truncate(), "global.search_truncate",
            &g.search_truncate_m);
  o.present(p.has_search_every_scans(), p.search_every_scans(), "global.search_every_scans",
            &g.search_every_scans);
  o.present(p.has_new_hypotheses_per_search(), p.new_hypotheses_per_search(),
            "global.new_hypotheses_per_search", &g.new_hypotheses_per_search);
  o.present(p.has_separation(), p.separation(), "global.separation", &g.separation_m);
  o.present(p.has_separation_rotation(), p.separation_rotation(), "global.separation_rotation",
            &g.separation_rad);
  o.present(p.has_max_hypotheses(), p.max_hypotheses(), "global.max_hypotheses", &g.max_hypotheses);
  o.present(p.has_refine_iterations(), p.refine_iterations(), "global.refine_iterations",
            &g.refine_iterations);
  o.present(p.has_min_scans(), p.min_scans(), "global.min_scans", &g.min_scans);
  o.present(p.has_min_travel(), p.min_travel(), "global.min_travel", &g.min_travel_m);
  o.present(p.has_min_rotation(), p.min_rotation(), "global.min_rotation", &g.min_rotation_rad);
  o.present(p.has_min_searches(), p.min_searches(), "global.min_searches", &g.min_searches);
  o.present(p.has_max_fix_fitness(), p.max_fix_fitness(), "global.max_fix_fitness",
            &g.max_fix_fitness_m);
  o.present(p.has_evidence_floor(), p.evidence_floor(), "global.evidence_floor",
            &g.evidence_floor_m);
  o.present(p.has_evidence_beams(), p.evidence_beams(), "global.evidence_beams", &g.evidence_beams);
  o.present(p.has_evidence_min_scans(), p.evidence_min_scans(), "global.evidence_min_scans",
            &g.evidence_min_scans);
  o.present(p.has_evidence_window_scans(), p.evidence_window_scans(),
            "global.evidence_window_scans", &g.evidence_window_scans);
  o.present(p.has_dominance_nats(), p.dominance_nats(), "global.dominance_nats", &g.dominance_nats);
  o.present(p.has_drop_nats(), p.drop_nats(), "global.drop_nats", &g.drop_nats);
  o.present(p.has_background_search_every_scans(), p.background_search_every_scans(),
            "global.background_search_every_scans", &g.background_search_every_scans);
  o.present(p.has_background_seed_samples(), p.background_seed_samples(),
            "global.background_seed_samples", &g.background_seed_samples);
}

v1::SessionConfig::Mcl mcl_to_proto(const MclConfig& m) {
  v1::SessionConfig::Mcl p;
  p.set_min_particles(to_u32(m.min_particles));
  p.set_max_particles(to_u32(m.max_particles));
  p.set_kld_err(m.kld_err);
  p.set_kld_z(m.kld_z);
  p.set_bin_size(m.bin_size_m);
  p.set_bin_size_rotation(m.bin_size_rad);
  p.set_alpha1(m.alpha1);
  p.set_alpha2(m.alpha2);
  p.set_alpha3(m.alpha3);
  p.set_alpha4(m.alpha4);
  p.set_update_min_d(m.update_min_d_m);
  p.set_update_min_a(m.update_min_a_rad);
  p.set_resample_interval(to_u32(m.resample_interval));
  p.set_recovery_alpha_slow(m.recovery_alpha_slow);
  p.set_recovery_alpha_fast(m.recovery_alpha_fast);
  p.set_max_beams(to_u32(m.max_beams));
  p.set_sigma_hit(m.sigma_hit_m);
  p.set_z_hit(m.z_hit);
  p.set_z_rand(m.z_rand);
  p.set_likelihood_max_dist(m.likelihood_max_dist_m);
  p.set_global_localization(m.global_localization);
  p.set_initial_std(m.initial_std_m);
  p.set_initial_std_rotation(m.initial_std_rad);
  p.set_converged_spread(m.converged_spread_m);
  p.set_converged_spread_rotation(m.converged_spread_rad);
  return p;
}

void mcl_from_proto(const v1::SessionConfig::Mcl& p, Overrider& o, MclConfig& m) {
  o.present(p.has_min_particles(), p.min_particles(), "mcl.min_particles", &m.min_particles);
  o.present(p.has_max_particles(), p.max_particles(), "mcl.max_particles", &m.max_particles);
  o.present(p.has_kld_err(), p.kld_err(), "mcl.kld_err", &m.kld_err);
  o.present(p.has_kld_z(), p.kld_z(), "mcl.kld_z", &m.kld_z);
  o.present(p.has_bin_size(), p.bin_size(), "mcl.bin_size", &m.bin_size_m);
  o.present(p.has_bin_size_rotation(), p.bin_size_rotation(), "mcl.bin_size_rotation",
            &m.bin_size_rad);
  o.present(p.has_alpha1(), p.alpha1(), "mcl.alpha1", &m.alpha1);
  o.present(p.has_alpha2(), p.alpha2(), "mcl.alpha2", &m.alpha2);
  o.present(p.has_alpha3(), p.alpha3(), "mcl.alpha3", &m.alpha3);
  o.present(p.has_alpha4(), p.alpha4(), "mcl.alpha4", &m.alpha4);
  o.present(p.has_update_min_d(), p.update_min_d(), "mcl.update_min_d", &m.update_min_d_m);
  o.present(p.has_update_min_a(), p.update_min_a(), "mcl.update_min_a", &m.update_min_a_rad);
  o.present(p.has_resample_interval(), p.resample_interval(), "mcl.resample_interval",
            &m.resample_interval);
  o.present(p.has_recovery_alpha_slow(), p.recovery_alpha_slow(), "mcl.recovery_alpha_slow",
            &m.recovery_alpha_slow);
  o.present(p.has_recovery_alpha_fast(), p.recovery_alpha_fast(), "mcl.recovery_alpha_fast",
            &m.recovery_alpha_fast);
  o.present(p.has_max_beams(), p.max_beams(), "mcl.max_beams", &m.max_beams);
  o.present(p.has_sigma_hit(), p.sigma_hit(), "mcl.sigma_hit", &m.sigma_hit_m);
  o.present(p.has_z_hit(), p.z_hit(), "mcl.z_hit", &m.z_hit);
  o.present(p.has_z_rand(), p.z_rand(), "mcl.z_rand", &m.z_rand);
  o.present(p.has_likelihood_max_dist(), p.likelihood_max_dist(), "mcl.likelihood_max_dist",
            &m.likelihood_max_dist_m);
  o.present(p.has_global_localization(), p.global_localization(), &m.global_localization);
  o.present(p.has_initial_std(), p.initial_std(), "mcl.initial_std", &m.initial_std_m);
  o.present(p.has_initial_std_rotation(), p.initial_std_rotation(), "mcl.initial_std_rotation",
            &m.initial_std_rad);
  o.present(p.has_converged_spread(), p.converged_spread(), "mcl.converged_spread",
            &m.converged_spread_m);
  o.present(p.has_converged_spread_rotation(), p.converged_spread_rotation(),
            "mcl.converged_spread_rotation", &m.converged_spread_rad);
}

}  // namespace

v1::SessionConfig to_proto(const LocalizerConfig& c) {
  v1::SessionConfig p;
  const OptimizerConfig& o = c.optimizer;
  p.set_optimizer(to_proto(o.kind));
  p.set_population(to_u32(selected_population(o)));
  p.set_pso_population(to_u32(o.pso.population));
  p.set_ga_population(to_u32(o.ga.population));
  p.set_geo_population(to_u32(o.geo.population));
  p.set_iterations(to_u32(o.stopping.max_iterations));
  p.set_pso_inertia(o.pso.inertia);
  p.set_pso_cognitive(o.pso.cognitive);
  p.set_pso_social(o.pso.social);
  p.set_pso_neighborhood(o.pso.neighborhood);
  p.set_pso_neighborhood_radius(to_u32(o.pso.neighborhood_radius));
  p.set_pso_max_velocity_fraction(o.pso.max_velocity_fraction);
  p.set_early_stop_iterations(to_u32(o.stopping.stall_iterations));
  p.set_early_stop_tolerance(o.stopping.stall_tolerance);
  p.set_ga_bits_per_gene(to_u32(o.ga.bits_per_gene));
  p.set_ga_crossover_rate(o.ga.crossover_rate);
  p.set_ga_elites(to_u32(o.ga.elites));
  p.set_ga_initial_mutation_rate(o.ga.initial_mutation_rate);
  p.set_ga_mutation_factor(o.ga.mutation_factor);
  p.set_ga_min_mutation_rate(o.ga.min_mutation_rate);
  p.set_ga_max_mutation_rate(o.ga.max_mutation_rate);
  p.set_geo_attack_propensity_initial(o.geo.attack_propensity_initial);
  p.set_geo_attack_propensity_final(o.geo.attack_propensity_final);
  p.set_geo_cruise_propensity_initial(o.geo.cruise_propensity_initial);
  p.set_geo_cruise_propensity_final(o.geo.cruise_propensity_final);

  const AlmConfig& a = c.alm;
  p.set_alm_enabled(a.enabled);
  p.set_alm_check(to_proto(a.check));
  p.set_alm_max_translation_error(a.max_translation_error_m);
  p.set_alm_max_rotation_error(a.max_rotation_error_rad);
  p.set_alm_max_repeats(to_u32(a.max_repeats));
  p.set_alm_hypotheses(to_u32(a.hypotheses));
  p.set_alm_lost_after_unverified(to_u32(a.lost_after_unverified));
  p.set_alm_min_pair_translation(a.min_pair_translation_m);
  p.set_alm_min_pair_rotation(a.min_pair_rotation_rad);
  p.set_alm_hypothesis_separation(a.hypothesis_separation_m);
  p.set_alm_hypothesis_separation_rotation(a.hypothesis_separation_rad);

  p.set_central_beams(to_u32(c.beams.central_beams));
  p.set_max_usable_range(c.beams.max_usable_range_m);
  p.set_max_beams_per_laser(to_u32(c.beams.max_beams_per_laser));
  p.set_distance_mode(to_proto(c.distance.mode));
  p.set_distance_point_spacing(c.distance.point_spacing_m);
  p.set_distance_field_resolution(c.distance.field_resolution_m);
  p.set_distance_field_margin(c.distance.field_margin_m);
  p.set_fitness_truncate(c.fitness.truncate_m);
  p.set_fitness_outside_penalty(c.fitness.outside_penalty_m);
  p.set_seed(c.seed);
  *p.mutable_initial_pose() = to_proto(c.initial_pose);
  p.set_tracking_window(c.tracking.window_m);
  p.set_tracking_window_rotation(c.tracking.window_rad);
  p.set_refinement_iterations(to_u32(c.refinement.iterations));
  p.set_refinement_initial_step(c.refinement.initial_step_m);
  p.set_refinement_initial_step_rotation(c.refinement.initial_step_rad);
  p.set_alm_hypothesis_fitness_margin(a.hypothesis_fitness_margin_m);
  p.set_alm_pair_fitness_gate(a.pair_fitness_gate_m);
  p.set_alm_gate_repeats(to_u32(a.gate_repeats));
  p.set_alm_pool_hypotheses(a.pool_hypotheses);
  p.set_alm_pool_capacity(to_u32(a.pool_capacity));
  *p.mutable_tracking() = tracking_to_proto(c.tracking);
  *p.mutable_global() = global_to_proto(c.global);
  *p.mutable_mcl() = mcl_to_proto(c.mcl);
  return p;
}

Result<LocalizerConfig> from_proto(const v1::SessionConfig& p) {
  LocalizerConfig c;
  if (p.preset().empty() || p.preset() == "default") {
    c = default_preset();
  } else if (p.preset() == "paper") {
    c = paper_preset();
  } else if (p.preset() == "room") {
    c = room_preset();
  } else if (p.preset() == "building") {
    c = building_preset();
  } else {
    return make_error("config.preset is '" + p.preset() +
                      "', expected 'default', 'paper', 'room' or 'building'");
  }
  Overrider o;
  OptimizerConfig& opt = c.optimizer;
  switch (p.optimizer()) {
    case v1::OPTIMIZER_UNSPECIFIED:
      break;
    case v1::OPTIMIZER_PSO:
      opt.kind = OptimizerKind::kPso;
      break;
    case v1::OPTIMIZER_GA:
      opt.kind = OptimizerKind::kGa;
      break;
    case v1::OPTIMIZER_GEO:
      opt.kind = OptimizerKind::kGeo;
      break;
    case v1::OPTIMIZER_ODOMETRY:
      opt.kind = OptimizerKind::kOdometry;
      break;
    case v1::OPTIMIZER_MCL:
      opt.kind = OptimizerKind::kMcl;
      break;
    default:
      o.fail("config.optimizer is " + std::to_string(p.optimizer()) +
             ", not a known OptimizerKind");
  }
  int population = 0;
  o.plain(p.population(), "population", &population);
  if (population != 0) opt.pso.population = opt.ga.population = opt.geo.population = population;
  o.present(p.has_pso_population(), p.pso_population(), "pso_population", &opt.pso.population);
  o.present(p.has_ga_population(), p.ga_population(), "ga_population", &opt.ga.population);
  o.present(p.has_geo_population(), p.geo_population(), "geo_population", &opt.geo.population);
  o.plain(p.iterations(), "iterations", &opt.stopping.max_iterations);
  o.plain(p.pso_inertia(), "pso_inertia", &opt.pso.inertia);
  o.plain(p.pso_cognitive(), "pso_cognitive", &opt.pso.cognitive);
  o.plain(p.pso_social(), "pso_social", &opt.pso.social);
  o.plain(p.pso_neighborhood(), "pso_neighborhood", &opt.pso.neighborhood);
  o.present(p.has_pso_neighborhood_radius(), p.pso_neighborhood_radius(), "pso_neighborhood_radius",
            &opt.pso.neighborhood_radius);
  o.present(p.has_pso_max_velocity_fraction(), p.pso_max_velocity_fraction(),
            "pso_max_velocity_fraction", &opt.pso.max_velocity_fraction);
  o.present(p.has_early_stop_iterations(), p.early_stop_iterations(), "early_stop_iterations",
            &opt.stopping.stall_iterations);
  o.present(p.has_early_stop_tolerance(), p.early_stop_tolerance(), "early_stop_tolerance",
            &opt.stopping.stall_tolerance);
  o.present(p.has_ga_bits_per_gene(), p.ga_bits_per_gene(), "ga_bits_per_gene",
            &opt.ga.bits_per_gene);
  o.present(p.has_ga_crossover_rate(), p.ga_crossover_rate(), "ga_crossover_rate",
            &opt.ga.crossover_rate);
  o.present(p.has_ga_elites(), p.ga_elites(), "ga_elites", &opt.ga.elites);
  o.present(p.has_ga_initial_mutation_rate(), p.ga_initial_mutation_rate(),
            "ga_initial_mutation_rate", &opt.ga.initial_mutation_rate);
  o.present(p.has_ga_mutation_factor(), p.ga_mutation_factor(), "ga_mutation_factor",
            &opt.ga.mutation_factor);
  o.present(p.has_ga_min_mutation_rate(), p.ga_min_mutation_rate(), "ga_min_mutation_rate",
            &opt.ga.min_mutation_rate);
  o.present(p.has_ga_max_mutation_rate(), p.ga_max_mutation_rate(), "ga_max_mutation_rate",
            &opt.ga.max_mutation_rate);
  o.present(p.has_geo_attack_propensity_initial(), p.geo_attack_propensity_initial(),
            "geo_attack_propensity_initial", &opt.geo.attack_propensity_initial);
  o.present(p.has_geo_attack_propensity_final(), p.geo_attack_propensity_final(),
            "geo_attack_propensity_final", &opt.geo.attack_propensity_final);
  o.present(p.has_geo_cruise_propensity_initial(), p.geo_cruise_propensity_initial(),
            "geo_cruise_propensity_initial", &opt.geo.cruise_propensity_initial);
  o.present(p.has_geo_cruise_propensity_final(), p.geo_cruise_propensity_final(),
            "geo_cruise_propensity_final", &opt.geo.cruise_propensity_final);

  AlmConfig& a = c.alm;
  if (p.has_alm_enabled()) a.enabled = p.alm_enabled();
  switch (p.alm_check()) {
    case v1::ALM_CHECK_UNSPECIFIED:
      break;
    case v1::ALM_CHECK_SE2:
      a.check = AlmCheck::kSe2;
      break;
    case v1::ALM_CHECK_MAGNITUDE:
      a.check = AlmCheck::kMagnitude;
      break;
    default:
      o.fail("config.alm_check is " + std::to_string(p.alm_check()) + ", not a known AlmCheck");
  }
  o.plain(p.alm_max_translation_error(), "alm_max_translation_error", &a.max_translation_error_m);
  o.plain(p.alm_max_rotation_error(), "alm_max_rotation_error", &a.max_rotation_error_rad);
  o.plain(p.alm_max_repeats(), "alm_max_repeats", &a.max_repeats);
  o.plain(p.alm_hypotheses(), "alm_hypotheses", &a.hypotheses);
  o.present(p.has_alm_lost_after_unverified(), p.alm_lost_after_unverified(),
            "alm_lost_after_unverified", &a.lost_after_unverified);
  o.present(p.has_alm_min_pair_translation(), p.alm_min_pair_translation(),
            "alm_min_pair_translation", &a.min_pair_translation_m);
  o.present(p.has_alm_min_pair_rotation(), p.alm_min_pair_rotation(), "alm_min_pair_rotation",
            &a.min_pair_rotation_rad);
  o.present(p.has_alm_hypothesis_separation(), p.alm_hypothesis_separation(),
            "alm_hypothesis_separation", &a.hypothesis_separation_m);
  o.present(p.has_alm_hypothesis_separation_rotation(), p.alm_hypothesis_separation_rotation(),
            "alm_hypothesis_separation_rotation", &a.hypothesis_separation_rad);

  o.present(p.has_central_beams(), p.central_beams(), "central_beams", &c.beams.central_beams);
  o.present(p.has_max_usable_range(), p.max_usable_range(), "max_usable_range",
            &c.beams.max_usable_range_m);
  o.present(p.has_max_beams_per_laser(), p.max_beams_per_laser(), "max_beams_per_laser",
            &c.beams.max_beams_per_laser);
  switch (p.distance_mode()) {
    case v1::DISTANCE_UNSPECIFIED:
      break;
    case v1::DISTANCE_FIELD:
      c.distance.mode = DistanceMode::kDistanceField;
      break;
    case v1::DISTANCE_EXACT_SEGMENTS:
      c.distance.mode = DistanceMode::kExactSegments;
      break;
    case v1::DISTANCE_EQUIDISTANT_POINTS:
      c.distance.mode = DistanceMode::kEquidistantPoints;
      break;
    default:
      o.fail("config.distance_mode is " + std::to_string(p.distance_mode()) +
             ", not a known DistanceMode");
  }
  o.present(p.has_distance_point_spacing(), p.distance_point_spacing(), "distance_point_spacing",
            &c.distance.point_spacing_m);
  o.present(p.has_distance_field_resolution(), p.distance_field_resolution(),
            "distance_field_resolution", &c.distance.field_resolution_m);
  o.present(p.has_distance_field_margin(), p.distance_field_margin(), "distance_field_margin",
            &c.distance.field_margin_m);
  o.present(p.has_fitness_truncate(), p.fitness_truncate(), "fitness_truncate",
            &c.fitness.truncate_m);
  o.present(p.has_fitness_outside_penalty(), p.fitness_outside_penalty(), "fitness_outside_penalty",
            &c.fitness.outside_penalty_m);
  if (p.has_seed()) c.seed = p.seed();
  if (p.has_initial_pose()) {
    Result<Pose2> pose = from_proto(p.initial_pose(), "config.initial_pose");
    if (pose.ok()) {
      c.initial_pose = *pose;
    } else {
      o.fail(pose.error());
    }
  }
  o.present(p.has_tracking_window(), p.tracking_window(), "tracking_window", &c.tracking.window_m);
  o.present(p.has_tracking_window_rotation(), p.tracking_window_rotation(),
            "tracking_window_rotation", &c.tracking.window_rad);
  o.present(p.has_refinement_iterations(), p.refinement_iterations(), "refinement_iterations",
            &c.refinement.iterations);
  o.present(p.has_refinement_initial_step(), p.refinement_initial_step(), "refinement_initial_step",
            &c.refinement.initial_step_m);
  o.present(p.has_refinement_initial_step_rotation(), p.refinement_initial_step_rotation(),
            "refinement_initial_step_rotation", &c.refinement.initial_step_rad);
  o.present(p.has_alm_hypothesis_fitness_margin(), p.alm_hypothesis_fitness_margin(),
            "alm_hypothesis_fitness_margin", &a.hypothesis_fitness_margin_m);
  o.present(p.has_alm_pair_fitness_gate(), p.alm_pair_fitness_gate(), "alm_pair_fitness_gate",
            &a.pair_fitness_gate_m);
  o.present(p.has_alm_gate_repeats(), p.alm_gate_repeats(), "alm_gate_repeats", &a.gate_repeats);
  o.present(p.has_alm_pool_hypotheses(), p.alm_pool_hypotheses(), &a.pool_hypotheses);
  o.present(p.has_alm_pool_capacity(), p.alm_pool_capacity(), "alm_pool_capacity",
            &a.pool_capacity);
  if (p.has_tracking()) tracking_from_proto(p.tracking(), o, c.tracking);
  if (p.has_global()) global_from_proto(p.global(), o, c.global);
  if (p.has_mcl()) mcl_from_proto(p.mcl(), o, c.mcl);
  c.record_swarm = false;

  if (!o.error().empty()) return make_error(o.error());
  if (Status s = validate(c); !s.ok()) return make_error("config: " + s.error());
  // The core checks MclConfig when it builds an MCL localizer; check it here when it
  // will be used so CreateSession, not the first scan, reports it.
  const bool uses_mcl = opt.kind == OptimizerKind::kMcl ||
                        (c.global.enabled && c.global.tracker == GlobalTracker::kMcl);
  if (uses_mcl) {
    if (Status s = validate(c.mcl); !s.ok()) return make_error("config: " + s.error());
  }
  return c;
}

}  // namespace psoloc
