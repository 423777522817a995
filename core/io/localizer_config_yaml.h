#pragma once

// LocalizerConfig <-> YAML (the `--config CONFIG.yaml` file), a loop over the schema
// rows. Every field of LocalizerConfig is settable; unset keys keep the preset's value. Unknown
// keys are errors, so a typo never silently runs with a default.

#include <filesystem>
#include <string>

#include "core/common/result.h"
#include "core/localize/localizer_config.h"

namespace psoloc {

// Applies the YAML text on top of `base` (e.g. default_preset()). The key `preset:
// <name>` (core/config/config_presets.h) picks the base first. The keys are the rows
// of core/config/config_schema.h. Errors name the key, e.g.
// "config.yaml: optimizer.pso.population: expected an integer".
Result<LocalizerConfig> parse_localizer_config(const std::string& yaml_text,
                                               const std::string& source_name,
                                               const LocalizerConfig& base);
Result<LocalizerConfig> load_localizer_config(const std::filesystem::path& path,
                                              const LocalizerConfig& base);
// A full YAML dump of the config (every schema row, in display units), which
// parse_localizer_config reads back to the same config.
std::string to_yaml(const LocalizerConfig& config);

}  // namespace psoloc
