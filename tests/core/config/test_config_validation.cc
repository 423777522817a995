#include "core/config/config_validation.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/config/config_schema.h"
#include "core/optimize/optimizer_config.h"

namespace psoloc {
namespace {

using ::testing::StartsWith;

// The value just outside a finite bound, in SI, of the row's type.
std::vector<ConfigValue> outside(const ConfigRow& row) {
  std::vector<ConfigValue> values;
  const ConfigRange& r = row.range;
  if (row.type == ConfigType::kNumber) {
    if (std::isfinite(r.min))
      values.emplace_back(r.min_open ? r.min : std::nextafter(r.min, -1e300));
    if (std::isfinite(r.max))
      values.emplace_back(r.max_open ? r.max : std::nextafter(r.max, 1e300));
    values.emplace_back(std::numeric_limits<double>::quiet_NaN());
    values.emplace_back(std::numeric_limits<double>::infinity());
  } else if (row.type == ConfigType::kInteger && !row.unsigned64) {
    if (std::isfinite(r.min)) values.emplace_back(static_cast<int64_t>(r.min) - 1);
    if (std::isfinite(r.max)) values.emplace_back(static_cast<int64_t>(r.max) + 1);
  }
  return values;
}

// Every row's range is enforced, and the message names the row's key.
TEST(ConfigValidation, EveryRangeIsCheckedWithTheKeyInTheMessage) {
  size_t checked = 0;
  for (const ConfigRow& row : config_schema()) {
    for (const ConfigValue& value : outside(row)) {
      LocalizerConfig c = default_preset();
      if (!row.set(c, value).ok()) continue;  // the field cannot even hold it
      const Status s = validate(c);
      ASSERT_FALSE(s.ok()) << row.key << " = " << format_value(value);
      EXPECT_THAT(s.error(), StartsWith(row.key + " is ")) << row.key;
      ++checked;
    }
  }
  EXPECT_GT(checked, config_schema().size());
}

TEST(ConfigValidation, MessagesUseTheDisplayUnit) {
  LocalizerConfig c = default_preset();
  c.alm.max_rotation_error_rad = 0.0;
  EXPECT_EQ(validate(c).error(), "alm.max_rotation_error_deg is 0, must be > 0");
  c = default_preset();
  c.optimizer.pso.population = 1;
  EXPECT_EQ(validate(c).error(), "optimizer.pso.population is 1, must be in [2, 100000]");
}

// Found by fuzz_proto_session_config: 1e307 rad is finite, but in degrees it is
// inf, which YAML and the wire would carry and then refuse when read back.
TEST(ConfigValidation, AValueThatOverflowsInItsDisplayUnitIsRefused) {
  LocalizerConfig c = default_preset();
  c.initial_pose.theta = 1e307;
  EXPECT_EQ(validate(c).error(), "initial_pose.theta_deg is inf, must be finite");
}

TEST(ConfigValidation, CrossFieldRules) {
  const auto error = [](auto mutate) {
    LocalizerConfig c = default_preset();
    mutate(c);
    const Status s = validate(c);
    return s.ok() ? std::string("ok") : s.error();
  };
  EXPECT_THAT(error([](LocalizerConfig& c) { c.optimizer.ga.elites = c.optimizer.ga.population; }),
              StartsWith("optimizer.ga.elites is 70, must be < optimizer.ga.population"));
  EXPECT_THAT(error([](LocalizerConfig& c) { c.optimizer.ga.max_mutation_rate = 0.0; }),
              StartsWith("optimizer.ga.max_mutation_rate is 0, must be >="));
  EXPECT_THAT(error([](LocalizerConfig& c) { c.mcl.max_particles = 10; }),
              StartsWith("mcl.max_particles is 10, must be >= mcl.min_particles"));
  EXPECT_THAT(error([](LocalizerConfig& c) { c.mcl.z_hit = c.mcl.z_rand = 0.0; }),
              StartsWith("mcl.z_hit and mcl.z_rand"));
  EXPECT_THAT(error([](LocalizerConfig& c) { c.global.seeds = c.global.seed_samples + 1; }),
              StartsWith("global.seeds is 30001, must be <= global.seed_samples"));
  EXPECT_THAT(error([](LocalizerConfig& c) { c.global.seeds = c.global.copies_per_seed = 1; }),
              StartsWith("global.seeds * global.copies_per_seed is 1"));
  EXPECT_THAT(error([](LocalizerConfig& c) { c.global.drop_nats = 1.0; }),
              StartsWith("global.drop_nats is 1, must be >= global.dominance_nats"));
}

// The optimizers' own preconditions (make_optimizer) accept the whole schema range:
// once validate() passes, no optimizer refuses to run (issue 11: the GA's bits used
// to be [2, 30] in one validator and [1, 32] in the other).
TEST(ConfigValidation, OptimizersAcceptEveryValidatedConfig) {
  for (const ConfigRow& row : config_schema()) {
    const bool numeric = row.type == ConfigType::kInteger || row.type == ConfigType::kNumber;
    if (!row.key.starts_with("optimizer.") || !numeric) {
      continue;
    }
    for (const double bound : {row.range.min, row.range.max}) {
      if (!std::isfinite(bound) ||
          (bound == row.range.min ? row.range.min_open : row.range.max_open)) {
        continue;
      }
      LocalizerConfig c = default_preset();
      c.optimizer.ga.min_mutation_rate = 0.0;
      c.optimizer.ga.max_mutation_rate = 1.0;
      const ConfigValue value = row.type == ConfigType::kInteger
                                    ? ConfigValue{static_cast<int64_t>(bound)}
                                    : ConfigValue{bound};
      ASSERT_TRUE(row.set(c, value).ok()) << row.key;
      if (!validate(c).ok()) continue;  // a cross-field partner (ga.elites < population)
      for (const OptimizerKind kind :
           {OptimizerKind::kPso, OptimizerKind::kGa, OptimizerKind::kGeo}) {
        c.optimizer.kind = kind;
        const auto optimizer = make_optimizer(c.optimizer);
        EXPECT_TRUE(optimizer.ok()) << row.key << " = " << bound << ": " << optimizer.error();
      }
    }
  }
}

}  // namespace
}  // namespace psoloc
