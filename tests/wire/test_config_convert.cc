#include "wire/config_convert.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

#include "core/config/config_presets.h"
#include "core/config/config_schema.h"
#include "core/io/localizer_config_yaml.h"

namespace psoloc {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

// The values a row is walked through, in SI: the presets', the range's finite ends
// and 0 where the range allows it; flags both ways, choices every name.
std::vector<ConfigValue> walk_values(const ConfigRow& row) {
  std::vector<ConfigValue> values;
  for (const ConfigPreset& preset : config_presets()) values.push_back(row.get(preset.make()));
  const auto legal = [&](double v) {
    const ConfigRange& r = row.range;
    return std::isfinite(v) && (r.min_open ? v > r.min : v >= r.min) &&
           (r.max_open ? v < r.max : v <= r.max);
  };
  switch (row.type) {
    case ConfigType::kNumber:
      for (double v : {row.range.min, row.range.max, 0.0}) {
        if (legal(v)) values.emplace_back(v);
      }
      break;
    case ConfigType::kInteger:
      for (double v : {row.range.min, row.range.max, 0.0}) {
        if (!legal(v)) continue;
        if (row.unsigned64) {
          values.emplace_back(static_cast<uint64_t>(v));
        } else {
          values.emplace_back(static_cast<int64_t>(v));
        }
      }
      break;
    case ConfigType::kFlag:
      values.emplace_back(true);
      values.emplace_back(false);
      break;
    case ConfigType::kChoice:
      for (const std::string& name : row.choices) values.emplace_back(name);
      break;
  }
  return values;
}

// A config where `row` holds `value`. The partners of the few cross-field rules
// (config_validation.cc) are set so that every value of the row's range is legal.
LocalizerConfig with_value(const ConfigRow& row, const ConfigValue& value) {
  LocalizerConfig c = default_preset();
  c.optimizer.ga.min_mutation_rate = 0.0;
  c.optimizer.ga.max_mutation_rate = 1.0;
  c.mcl.min_particles = 1;
  c.mcl.max_particles = 1'000'000;
  c.global.seed_samples = 10'000'000;
  c.global.seeds = 2;  // a swarm of seeds * copies_per_seed >= 2 particles
  c.global.copies_per_seed = 1;
  if (row.key == "global.seed_samples" || row.key == "global.seeds") {
    c.global.seeds = 1;
    c.global.copies_per_seed = 2;
  }
  if (row.key == "global.seeds" && value != ConfigValue{int64_t{1}}) c.global.copies_per_seed = 1;
  EXPECT_TRUE(row.set(c, value).ok()) << row.key;
  return c;
}

// Issue 11: every key through YAML -> core -> wire -> core -> YAML at the presets'
// values, the range ends and 0: the same YAML, the same struct.
TEST(ConfigConvert, EveryKeyRoundTripsThroughYamlAndTheWire) {
  size_t walked = 0;
  for (const ConfigRow& row : config_schema()) {
    if (!row.travels) continue;
    for (const ConfigValue& value : walk_values(row)) {
      const LocalizerConfig start = with_value(row, value);
      const std::string yaml = to_yaml(start);
      Result<LocalizerConfig> read = parse_localizer_config(yaml, "walk", paper_preset());
      ASSERT_TRUE(read.ok()) << row.key << " = " << format_value(value) << ": " << read.error();
      Result<LocalizerConfig> wired = from_proto(to_proto(*read));
      ASSERT_TRUE(wired.ok()) << row.key << " = " << format_value(value) << ": " << wired.error();
      EXPECT_EQ(to_yaml(*wired), yaml) << row.key << " = " << format_value(value);
      EXPECT_EQ(row.get(*wired), value) << row.key;
      EXPECT_EQ(row.get(*read), value) << row.key;
      ++walked;
    }
  }
  EXPECT_GT(walked, 3 * config_schema().size());
}

TEST(ConfigConvert, PresetsTravelAsTheirNameAlone) {
  for (const ConfigPreset& preset : config_presets()) {
    const v1::SessionConfig wire = to_proto(preset.make());
    // Presets with the same values (building, the default's former name) travel as
    // the first of them.
    std::string first_equal;
    for (const ConfigPreset& other : config_presets()) {
      if (first_equal.empty() && other.make() == preset.make()) first_equal = other.name;
    }
    EXPECT_EQ(wire.preset(), first_equal);
    EXPECT_EQ(wire.overrides_size(), 0) << preset.name;
    Result<LocalizerConfig> back = from_proto(wire);
    ASSERT_TRUE(back.ok()) << back.error();
    EXPECT_EQ(to_yaml(*back), to_yaml(preset.make()));
  }
  Result<LocalizerConfig> empty = from_proto(v1::SessionConfig{});
  ASSERT_TRUE(empty.ok()) << empty.error();
  EXPECT_EQ(to_yaml(*empty), to_yaml(default_preset()));
}

// The bug of issue 11: plain proto fields dropped legal zeros.
TEST(ConfigConvert, ZerosOverrideThePreset) {
  LocalizerConfig zeros = default_preset();
  zeros.optimizer.pso.neighborhood = 0.0;
  zeros.optimizer.pso.inertia = 0.0;
  zeros.alm.max_repeats = 0;
  zeros.alm.pair_fitness_gate_m = 0.0;
  zeros.optimizer.ga.gray_code = true;  // travelled in neither YAML nor proto before
  Result<LocalizerConfig> back = from_proto(to_proto(zeros));
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_EQ(back->optimizer.pso.neighborhood, 0.0);
  EXPECT_EQ(back->optimizer.pso.inertia, 0.0);
  EXPECT_EQ(back->alm.max_repeats, 0);
  EXPECT_EQ(back->alm.pair_fitness_gate_m, 0.0);
  EXPECT_TRUE(back->optimizer.ga.gray_code);
  EXPECT_EQ(to_yaml(*back), to_yaml(zeros));
}

TEST(ConfigConvert, TypedFieldsAndOverrides) {
  v1::SessionConfig wire;
  wire.set_preset("paper");
  wire.set_optimizer("ga");
  wire.set_seed(0);  // present: 0 overrides
  wire.mutable_initial_pose()->set_x(1.5);
  v1::ConfigOverride* o = wire.add_overrides();
  o->set_key("alm.max_rotation_error_deg");
  o->set_number(10.0);
  o = wire.add_overrides();
  o->set_key("beams.central_beams");
  o->set_integer(0);
  Result<LocalizerConfig> c = from_proto(wire);
  ASSERT_TRUE(c.ok()) << c.error();
  EXPECT_EQ(c->optimizer.kind, OptimizerKind::kGa);
  EXPECT_EQ(c->seed, 0U);
  EXPECT_EQ(c->initial_pose.x, 1.5);
  EXPECT_NEAR(c->alm.max_rotation_error_rad, 10.0 * kPi / 180.0, 1e-15);
  EXPECT_EQ(c->beams.central_beams, 0);
  EXPECT_EQ(c->alm.check, AlmCheck::kMagnitude);  // the paper's, untouched
}

TEST(ConfigConvert, ErrorsNameTheKey) {
  struct Case {
    std::function<void(v1::SessionConfig&)> mutate;
    std::string message_prefix;
  };
  const auto add = [](v1::SessionConfig& c, const std::string& key) {
    v1::ConfigOverride* o = c.add_overrides();
    o->set_key(key);
    return o;
  };
  const std::vector<Case> cases = {
      {[](v1::SessionConfig& c) { c.set_preset("fast"); },
       "config.preset: unknown preset 'fast' (expected default, paper, room or building)"},
      {[](v1::SessionConfig& c) { c.set_optimizer("annealing"); },
       "config.optimizer: optimizer.kind: "},
      {[&](v1::SessionConfig& c) { add(c, "optimizer.pso.populaton")->set_integer(40); },
       "config.overrides[0]: unknown key 'optimizer.pso.populaton'; did you mean "
       "optimizer.pso.population"},
      {[&](v1::SessionConfig& c) { add(c, "optimizer.pso.inertia")->set_number(std::nan("")); },
       "config: optimizer.pso.inertia is nan, must be finite"},
      {[&](v1::SessionConfig& c) { add(c, "optimizer.pso.population")->set_number(40.0); },
       "config.overrides[0]: optimizer.pso.population: expected an integer"},
      {[&](v1::SessionConfig& c) { add(c, "optimizer.pso.population"); },
       "config.overrides[0] (optimizer.pso.population): no value"},
      {[&](v1::SessionConfig& c) {
         add(c, "alm.max_repeats")->set_integer(3);
         add(c, "alm.max_repeats")->set_integer(4);
       },
       "config.overrides[1]: alm.max_repeats is set twice"},
      {[&](v1::SessionConfig& c) {
         add(c, "optimizer.pso.population")->set_integer(3'000'000'000);
       },
       "config.overrides[0]: optimizer.pso.population is 3000000000, out of range"},
      {[&](v1::SessionConfig& c) { add(c, "optimizer.pso.population")->set_integer(1); },
       "config: optimizer.pso.population is 1, must be in [2, 100000]"},
      {[&](v1::SessionConfig& c) { add(c, "record_swarm")->set_flag(true); },
       "config.overrides[0]: record_swarm is not settable on a server"},
      {[](v1::SessionConfig& c) {
         c.mutable_initial_pose()->set_x(std::numeric_limits<double>::infinity());
       },
       "config: initial_pose.x_m is inf, must be finite"},
      {[&](v1::SessionConfig& c) { add(c, "alm.max_rotation_error_deg")->set_number(0.0); },
       "config: alm.max_rotation_error_deg is 0, must be > 0"},
      {[&](v1::SessionConfig& c) { add(c, "global.tracker")->set_choice("ekf"); },
       "config.overrides[0]: global.tracker: unknown global tracker 'ekf'"},
  };
  for (const Case& c : cases) {
    v1::SessionConfig proto;
    c.mutate(proto);
    Result<LocalizerConfig> config = from_proto(proto);
    ASSERT_FALSE(config.ok()) << c.message_prefix;
    EXPECT_THAT(config.error(), StartsWith(c.message_prefix));
  }
  v1::SessionConfig typo;
  add(typo, "populaton")->set_integer(3);
  EXPECT_THAT(from_proto(typo).error(), HasSubstr("psoloc config schema"));
}

}  // namespace
}  // namespace psoloc
