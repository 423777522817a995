#include "core/config/config_presets.h"

namespace psoloc {

const std::vector<ConfigPreset>& config_presets() {
  static const std::vector<ConfigPreset> presets = {
      {"default",
       "what runs without flags, on any map: global search with hypotheses, LOCALIZED only "
       "when one dominates, windowed tracking",
       default_preset},
      {"paper", "the paper's Table 1: magnitude check, Eq. (2) points, 44 deg FOV, 3.5 m",
       paper_preset},
      {"room",
       "the room-scale Algorithm 4 pair (the default before the hypothesis set): "
       "verifies from two scans, unsafe on repeated structure",
       room_preset},
      // The name of the scripts and docs of earlier releases: the default is the
      // building-scale machinery, on every map.
      {"building", "the default's former name (it was the building-scale preset)", default_preset},
  };
  return presets;
}

std::vector<std::string> config_preset_names() {
  std::vector<std::string> names;
  for (const ConfigPreset& preset : config_presets()) names.push_back(preset.name);
  return names;
}

Result<LocalizerConfig> preset_config(std::string_view name) {
  if (name.empty()) return config_presets().front().make();
  std::string expected;
  const auto& presets = config_presets();
  for (size_t i = 0; i < presets.size(); ++i) {
    if (presets[i].name == name) return presets[i].make();
    expected += (i == 0 ? "" : i + 1 == presets.size() ? " or " : ", ") + presets[i].name;
  }
  return make_error("unknown preset '" + std::string(name) + "' (expected " + expected + ")");
}

PresetOverrides closest_preset_overrides(const LocalizerConfig& config) {
  PresetOverrides best;
  bool first = true;
  for (const ConfigPreset& preset : config_presets()) {
    const LocalizerConfig base = preset.make();
    PresetOverrides candidate{preset.name, {}};
    for (const ConfigRow& row : config_schema()) {
      if (!row.travels) continue;
      const ConfigValue value = row.get(config);
      if (value != row.get(base)) candidate.values.emplace_back(&row, to_display(row, value));
    }
    if (first || candidate.values.size() < best.values.size()) best = std::move(candidate);
    first = false;
  }
  return best;
}

}  // namespace psoloc
