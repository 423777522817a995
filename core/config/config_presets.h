#pragma once

// The named presets (`--preset`, `preset:` in YAML, SessionConfig.preset): the one
// list of their names. The values are the preset functions of localizer_config.h.

#include <string>
#include <string_view>
#include <vector>

#include "core/common/result.h"
#include "core/config/config_schema.h"
#include "core/localize/localizer_config.h"

namespace psoloc {

struct ConfigPreset {
  std::string name;
  std::string doc;  // one line
  LocalizerConfig (*make)();
};

// default first (what a user gets without flags), then paper, building.
const std::vector<ConfigPreset>& config_presets();
// Every preset name, in order, for option checks: {"default", "paper", "building"}.
std::vector<std::string> config_preset_names();
// "" is the default preset. Error: "unknown preset 'fast' (expected default, paper or building)".
Result<LocalizerConfig> preset_config(std::string_view name);

// A config as the preset it is closest to plus the rows that differ from it, in
// display units: what a config file or the wire needs to carry. Rows that do not
// travel (ConfigRow::travels) are left out.
struct PresetOverrides {
  std::string preset;
  std::vector<std::pair<const ConfigRow*, ConfigValue>> values;
};
PresetOverrides closest_preset_overrides(const LocalizerConfig& config);

}  // namespace psoloc
