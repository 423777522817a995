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
  c.optimizer.geo.population = 33;
  c.optimizer.stopping.max_iterations = 77;
  c.optimizer.stopping.stall_iterations = 9;
  c.optimizer.stopping.stall_tolerance = 1e-4;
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
  for (const LocalizerConfig& config : {default_preset(), paper_preset(), custom_config()}) {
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
       "config.preset is 'fast', expected 'default' or 'paper'"},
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
