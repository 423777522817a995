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

}  // namespace

v1::SessionConfig to_proto(const LocalizerConfig& c) {
  v1::SessionConfig p;
  const OptimizerConfig& o = c.optimizer;
  p.set_optimizer(to_proto(o.kind));
  p.set_population(to_u32(selected_population(o)));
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
  return p;
}

Result<LocalizerConfig> from_proto(const v1::SessionConfig& p) {
  LocalizerConfig c;
  if (p.preset().empty() || p.preset() == "default") {
    c = default_preset();
  } else if (p.preset() == "paper") {
    c = paper_preset();
  } else {
    return make_error("config.preset is '" + p.preset() + "', expected 'default' or 'paper'");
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
  c.record_swarm = false;

  if (!o.error().empty()) return make_error(o.error());
  if (Status s = validate(c); !s.ok()) return make_error("config: " + s.error());
  return c;
}

}  // namespace psoloc
