#include "core/config/config_presets.h"

#include <gtest/gtest.h>

#include "core/config/config_validation.h"

namespace psoloc {
namespace {

TEST(ConfigPresets, NamesPickThePresetFunctions) {
  EXPECT_EQ(config_preset_names(),
            (std::vector<std::string>{"default", "paper", "room", "building"}));
  EXPECT_TRUE(*preset_config("") == default_preset());
  EXPECT_TRUE(*preset_config("default") == default_preset());
  EXPECT_TRUE(*preset_config("paper") == paper_preset());
  EXPECT_TRUE(*preset_config("room") == room_preset());
  EXPECT_TRUE(*preset_config("building") == default_preset())
      << "building is the default's former name";
  const Result<LocalizerConfig> fast = preset_config("fast");
  ASSERT_FALSE(fast.ok());
  EXPECT_EQ(fast.error(), "unknown preset 'fast' (expected default, paper, room or building)");
}

TEST(ConfigPresets, EveryPresetIsValid) {
  for (const ConfigPreset& preset : config_presets()) {
    const Status s = validate(preset.make());
    EXPECT_TRUE(s.ok()) << preset.name << ": " << s.error();
  }
}

TEST(ConfigPresets, ClosestPresetCarriesOnlyTheDifferences) {
  LocalizerConfig c = room_preset();
  c.alm.max_repeats = 0;
  c.record_swarm = true;  // does not travel
  const PresetOverrides o = closest_preset_overrides(c);
  EXPECT_EQ(o.preset, "room");
  ASSERT_EQ(o.values.size(), 1U);
  EXPECT_EQ(o.values[0].first->key, "alm.max_repeats");
  EXPECT_EQ(o.values[0].second, ConfigValue{int64_t{0}});
}

}  // namespace
}  // namespace psoloc
