#include "core/config/config_schema.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstring>
#include <set>
#include <type_traits>

#include "core/config/config_presets.h"

namespace psoloc {
namespace {

TEST(ConfigSchema, KeysAreUniqueAndFound) {
  std::set<std::string> keys;
  for (const ConfigRow& row : config_schema()) {
    EXPECT_TRUE(keys.insert(row.key).second) << row.key << " twice";
    EXPECT_EQ(find_config_row(row.key), &row);
    EXPECT_FALSE(row.doc.empty()) << row.key;
    // Degrees where the key says so, and only there.
    const bool deg = row.key.ends_with("_deg");
    EXPECT_EQ(row.display_unit == "deg", deg) << row.key;
    EXPECT_EQ(row.unit == "rad", deg) << row.key;
    if (row.key.ends_with("_m")) {
      EXPECT_EQ(row.unit, "m") << row.key;
    }
  }
  EXPECT_EQ(find_config_row("optimizer.pso.populaton"), nullptr);
  EXPECT_THAT(config_key_suggestions("optimizer.pso.populaton"),
              ::testing::HasSubstr("optimizer.pso.population"));
}

// Every member of LocalizerConfig is reached by some row. Two configs that differ in
// every member (all bytes 0x00, all bytes 0x01: valid bools, enums and numbers) are
// both given every row's default value; they equal the default (operator== compares
// every member, ignoring padding) only if no member was left out.
TEST(ConfigSchema, EveryFieldOfLocalizerConfigIsARow) {
  static_assert(std::is_trivially_copyable_v<LocalizerConfig>);
  const LocalizerConfig defaults = default_preset();
  for (const unsigned char background : {0x00, 0x01}) {
    LocalizerConfig c;
    std::memset(static_cast<void*>(&c), background, sizeof c);
    ASSERT_FALSE(c == defaults);
    for (const ConfigRow& row : config_schema()) {
      ASSERT_TRUE(row.set(c, row.get(defaults)).ok()) << row.key;
    }
    EXPECT_TRUE(c == defaults) << "a member of LocalizerConfig is reached by no schema row "
                                  "(background 0x"
                               << std::hex << int{background} << ")";
  }
}

// Each row reaches a member of its own: changing one row changes the config, and
// changes nothing another row reads.
TEST(ConfigSchema, EachRowWritesItsOwnField) {
  const LocalizerConfig defaults = default_preset();
  for (const ConfigRow& row : config_schema()) {
    LocalizerConfig c = defaults;
    ConfigValue other;
    const ConfigValue value = row.get(defaults);
    if (const double* d = std::get_if<double>(&value)) other = *d + 1.0;
    if (const int64_t* i = std::get_if<int64_t>(&value)) other = *i + 1;
    if (const uint64_t* u = std::get_if<uint64_t>(&value)) other = *u + 1;
    if (const bool* b = std::get_if<bool>(&value)) other = !*b;
    if (std::holds_alternative<std::string>(value)) {
      for (const std::string& name : row.choices) {
        if (ConfigValue{name} != value) other = name;
      }
    }
    ASSERT_TRUE(row.set(c, other).ok()) << row.key;
    EXPECT_FALSE(c == defaults) << row.key;
    EXPECT_EQ(row.get(c), other) << row.key;
    for (const ConfigRow& rest : config_schema()) {
      if (&rest == &row) continue;
      EXPECT_EQ(rest.get(c), rest.get(defaults)) << row.key << " -> " << rest.key;
    }
  }
}

TEST(ConfigSchema, SetRefusesWrongTypesAndUnknownChoices) {
  LocalizerConfig c = default_preset();
  EXPECT_FALSE(find_config_row("optimizer.pso.population")->set(c, ConfigValue{40.0}).ok());
  EXPECT_FALSE(find_config_row("optimizer.pso.inertia")->set(c, ConfigValue{int64_t{1}}).ok());
  EXPECT_FALSE(find_config_row("alm.enabled")->set(c, ConfigValue{std::string("yes")}).ok());
  const Status annealing =
      find_config_row("optimizer.kind")->set(c, ConfigValue{std::string("sa")});
  ASSERT_FALSE(annealing.ok());
  EXPECT_THAT(annealing.error(), ::testing::StartsWith("optimizer.kind: "));
  const Status big =
      find_config_row("alm.max_repeats")->set(c, ConfigValue{int64_t{3'000'000'000}});
  ASSERT_FALSE(big.ok());
  EXPECT_EQ(big.error(), "alm.max_repeats is 3000000000, out of range");
  EXPECT_TRUE(c == default_preset());
}

TEST(ConfigSchema, DisplayUnitsRoundTripExactly) {
  const ConfigRow& row = *find_config_row("alm.max_rotation_error_deg");
  for (const double deg : {15.0, 10.0, 0.1, 359.999, 1e-9}) {
    const double rad = from_display(row, deg);
    EXPECT_EQ(to_display(row, rad), deg);
    EXPECT_EQ(from_display(row, to_display(row, rad)), rad);
  }
  EXPECT_EQ(format_number(0.8), "0.8");
  EXPECT_EQ(format_number(1e-6), "1e-06");
  EXPECT_EQ(format_value(ConfigValue{uint64_t{18446744073709551615ULL}}), "18446744073709551615");
}

}  // namespace
}  // namespace psoloc
