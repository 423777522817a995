#include "server/convert/config_convert.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/io/localizer_config_yaml.h"

namespace psoloc {
namespace {

// Every LocalizerConfig field changed from the defaults.
LocalizerConfig custom_config() {
  LocalizerConfig c = default_preset();
  c.optimizer.kind = OptimizerKind::kGa;
  c.optimizer.pso.population = 33;
  c.optimizer.ga.population = 33;
  c.optimizer.geo.population = 34;  // not the selected optimizer's: carried separately
  c.optimizer.stopping.max_iterations = 77;
  c.optimizer.stopping.stall_iterations = 9;
  c.optimizer.stopping.stall_tolerance = 2e-4;
  c.optimizer.pso.inertia = 0.7;
  c.optimizer.pso.cognitive = 1.9;
  c.optimizer.pso.social = 1.3;
  c.optimizer.pso.neighborhood = 0.5;
  c.optimizer.pso.neighborhood_radius = 2;
  c.optimizer.pso.max_velocity_fraction = 0.3;
  c.optimizer.ga.bits_per_gene = 12;
  c.optimizer.ga.crossover_rate = 0.9;
  c.optimizer.ga.elites = 2;
  c.optimizer.ga.initial_mutation_rate = 0.002;
  c.optimizer.ga.mutation_factor = 1.5;
  c.optimizer.ga.min_mutation_rate = 0.0015;
  c.optimizer.ga.max_mutation_rate = 0.04;
  c.optimizer.geo.attack_propensity_initial = 1.5;
  c.optimizer.geo.attack_propensity_final = 2.5;
  c.optimizer.geo.cruise_propensity_initial = 0.6;
  c.optimizer.geo.cruise_propensity_final = 0.4;
  c.alm.enabled = false;
  c.alm.check = AlmCheck::kMagnitude;
  c.alm.max_translation_error_m = 0.2;
  c.alm.max_rotation_error_rad = 0.3;
  c.alm.max_repeats = 5;
  c.alm.lost_after_unverified = 4;
  c.alm.min_pair_translation_m = 0.2;
  c.alm.min_pair_rotation_rad = 0.25;
  c.alm.hypotheses = 2;
  c.alm.hypothesis_separation_m = 0.4;
  c.alm.hypothesis_separation_rad = 0.6;
  c.tracking.window_m = 0.5;
  c.tracking.window_rad = 0.4;
  c.alm.hypothesis_fitness_margin_m = 0.03;
  c.alm.pair_fitness_gate_m = 0.07;
  c.alm.gate_repeats = 4;
  c.alm.pool_hypotheses = false;  // the default preset pools
  c.alm.pool_capacity = 9;
  c.tracking.continuous = true;
  c.tracking.lost_after_reanchors = 5;
  c.tracking.lost_fitness_m = 0.25;
  c.tracking.max_repeats = 2;
  c.tracking.prior_weight_m = 0.004;
  c.tracking.prior_sigma_m = 0.06;
  c.tracking.prior_sigma_rad = 0.07;
  c.tracking.start_from_initial_pose = true;
  GlobalSearchConfig& g = c.global;
  g.enabled = true;
  g.tracker = GlobalTracker::kMcl;
  g.seed_samples = 20000;
  g.seeds = 80;
  g.copies_per_seed = 2;
  g.seed_jitter_m = 0.25;
  g.seed_jitter_rad = 0.06;
  g.iterations = 25;
  g.max_velocity_m = 0.35;
  g.beams = 50;
  g.search_truncate_m = 0.8;
  g.search_every_scans = 5;
  g.new_hypotheses_per_search = 10;
  g.separation_m = 0.6;
  g.separation_rad = 0.3;
  g.max_hypotheses = 30;
  g.refine_iterations = 12;
  g.evidence_floor_m = 0.02;
  g.evidence_beams = 4.0;
  g.evidence_min_scans = 4;
  g.evidence_window_scans = 15;
  g.dominance_nats = 5.0;
  g.drop_nats = 11.0;
  g.background_search_every_scans = 7;
  g.background_seed_samples = 2000;
  g.min_scans = 7;
  g.min_travel_m = 1.5;
  g.min_rotation_rad = 0.9;
  g.min_searches = 3;
  g.max_fix_fitness_m = 0.12;
  MclConfig& m = c.mcl;
  m.min_particles = 400;
  m.max_particles = 1500;
  m.kld_err = 0.04;
  m.kld_z = 0.98;
  m.bin_size_m = 0.4;
  m.bin_size_rad = 0.15;
  m.alpha1 = 0.1;
  m.alpha2 = 0.15;
  m.alpha3 = 0.25;
  m.alpha4 = 0.3;
  m.update_min_d_m = 0.2;
  m.update_min_a_rad = 0.25;
  m.resample_interval = 2;
  m.recovery_alpha_slow = 0.002;
  m.recovery_alpha_fast = 0.2;
  m.max_beams = 40;
  m.sigma_hit_m = 0.15;
  m.z_hit = 0.6;
  m.z_rand = 0.4;
  m.likelihood_max_dist_m = 1.5;
  m.global_localization = false;
  m.initial_std_m = 0.3;
  m.initial_std_rad = 0.2;
  m.converged_spread_m = 0.4;
  m.converged_spread_rad = 0.3;
  c.refinement.iterations = 0;  // 0 differs from the default preset's 12
  c.refinement.initial_step_m = 0.03;
  c.refinement.initial_step_rad = 0.04;
  c.beams.central_beams = 11;
  c.beams.max_usable_range_m = 3.5;
  c.beams.max_beams_per_laser = 0;  // 0 differs from the default preset's 90
  c.fitness.truncate_m = 0.0;
  c.fitness.outside_penalty_m = 2.0;
  c.distance.mode = DistanceMode::kExactSegments;
  c.distance.point_spacing_m = 0.02;
  c.distance.field_resolution_m = 0.03;
  c.distance.field_margin_m = 0.5;
  c.seed = 12345;
  c.initial_pose = Pose2(1.0, 2.0, 0.5);
  return c;
}

TEST(ConfigConvert, RoundTripsPresetsAndACustomConfig) {
  for (const LocalizerConfig& config :
       {default_preset(), paper_preset(), building_preset(), custom_config()}) {
    Result<LocalizerConfig> back = from_proto(to_proto(config));
    ASSERT_TRUE(back.ok()) << back.error();
    EXPECT_EQ(to_yaml(*back), to_yaml(config));
  }
}

TEST(ConfigConvert, PresetsAreTheBase) {
  v1::SessionConfig proto;
  Result<LocalizerConfig> empty = from_proto(proto);
  ASSERT_TRUE(empty.ok()) << empty.error();
  EXPECT_EQ(to_yaml(*empty), to_yaml(default_preset()));
  proto.set_preset("default");
  EXPECT_EQ(to_yaml(*from_proto(proto)), to_yaml(default_preset()));
  proto.set_preset("paper");
  Result<LocalizerConfig> paper = from_proto(proto);
  ASSERT_TRUE(paper.ok()) << paper.error();
  EXPECT_EQ(to_yaml(*paper), to_yaml(paper_preset()));
  proto.set_preset("building");
  Result<LocalizerConfig> building = from_proto(proto);
  ASSERT_TRUE(building.ok()) << building.error();
  EXPECT_EQ(to_yaml(*building), to_yaml(building_preset()));
}

TEST(ConfigConvert, OptionalNestedFieldsOverrideEvenWithZero) {
  v1::SessionConfig proto;
  proto.set_preset("building");
  proto.set_alm_pair_fitness_gate(0.0);  // the twin gate off
  proto.mutable_tracking()->set_prior_weight(0.0);
  proto.mutable_global()->set_enabled(false);
  proto.mutable_global()->set_tracker(v1::GLOBAL_TRACKER_MCL);
  proto.mutable_mcl()->set_global_localization(false);
  Result<LocalizerConfig> config = from_proto(proto);
  ASSERT_TRUE(config.ok()) << config.error();
  EXPECT_EQ(config->alm.pair_fitness_gate_m, 0.0);
  EXPECT_EQ(config->tracking.prior_weight_m, 0.0);
  EXPECT_FALSE(config->global.enabled);
  EXPECT_EQ(config->global.tracker, GlobalTracker::kMcl);
  EXPECT_FALSE(config->mcl.global_localization);
  // Untouched: the building preset's values.
  EXPECT_TRUE(config->tracking.continuous);
  EXPECT_EQ(config->tracking.window_m, 0.3);
  EXPECT_EQ(config->mcl.initial_std_m, 0.1);
}

TEST(ConfigConvert, NonZeroFieldsOverrideThePreset) {
  v1::SessionConfig proto;
  proto.set_preset("paper");
  proto.set_population(40);
  proto.set_iterations(50);
  proto.set_seed(0);  // optional: present, so 0 overrides
  proto.set_central_beams(0);
  Result<LocalizerConfig> config = from_proto(proto);
  ASSERT_TRUE(config.ok()) << config.error();
  EXPECT_EQ(config->optimizer.pso.population, 40);
  EXPECT_EQ(config->optimizer.stopping.max_iterations, 50);
  EXPECT_EQ(config->seed, 0U);
  EXPECT_EQ(config->beams.central_beams, 0);
  // Untouched: the paper's values.
  EXPECT_EQ(config->alm.check, AlmCheck::kMagnitude);
  EXPECT_EQ(config->beams.max_usable_range_m, 3.5);
}

TEST(ConfigConvert, ErrorsNameTheField) {
  struct Case {
    std::function<void(v1::SessionConfig&)> mutate;
    std::string message_prefix;
  };
  const std::vector<Case> cases = {
      {[](v1::SessionConfig& c) { c.set_preset("fast"); },
       "config.preset is 'fast', expected 'default', 'paper', 'room' or 'building'"},
      {[](v1::SessionConfig& c) { c.set_pso_inertia(std::nan("")); }, "config.pso_inertia is NaN"},
      {[](v1::SessionConfig& c) { c.set_optimizer(static_cast<v1::OptimizerKind>(42)); },
       "config.optimizer is 42, not a known OptimizerKind"},
      {[](v1::SessionConfig& c) { c.set_population(3'000'000'000U); },
       "config.population is 3000000000, must be <= 2147483647"},
      {[](v1::SessionConfig& c) { c.set_population(1); }, "config: "},
      {[](v1::SessionConfig& c) {
         c.mutable_initial_pose()->set_x(std::numeric_limits<double>::infinity());
       },
       "config.initial_pose.x is inf, must be finite"},
      // One bad value in each group of fields added with the global search.
      {[](v1::SessionConfig& c) { c.set_alm_pair_fitness_gate(std::nan("")); },
       "config.alm_pair_fitness_gate is NaN"},
      {[](v1::SessionConfig& c) { c.set_alm_pool_capacity(0); }, "config: alm.pool_capacity"},
      {[](v1::SessionConfig& c) { c.mutable_tracking()->set_prior_sigma(-1.0); },
       "config: tracking.prior_sigma_m"},
      {[](v1::SessionConfig& c) { c.mutable_tracking()->set_lost_after_reanchors(3'000'000'000U); },
       "config.tracking.lost_after_reanchors is 3000000000, must be <= 2147483647"},
      {[](v1::SessionConfig& c) {
         c.mutable_global()->set_enabled(true);
         c.mutable_global()->set_seeds(0);
       },
       "config: global.seeds"},
      {[](v1::SessionConfig& c) {
         c.mutable_global()->set_max_velocity(std::numeric_limits<double>::infinity());
       },
       "config.global.max_velocity is inf, must be finite"},
      {[](v1::SessionConfig& c) {
         c.mutable_global()->set_tracker(static_cast<v1::GlobalTracker>(7));
       },
       "config.global.tracker is 7, not a known GlobalTracker"},
      {[](v1::SessionConfig& c) {
         c.set_optimizer(v1::OPTIMIZER_MCL);
         c.mutable_mcl()->set_min_particles(0);
       },
       "config: mcl.min_particles"},
  };
  for (const Case& c : cases) {
    v1::SessionConfig proto;
    c.mutate(proto);
    Result<LocalizerConfig> config = from_proto(proto);
    ASSERT_FALSE(config.ok()) << c.message_prefix;
    EXPECT_EQ(config.error().rfind(c.message_prefix, 0), 0U)
        << config.error() << " should start with " << c.message_prefix;
  }
}

}  // namespace
}  // namespace psoloc
