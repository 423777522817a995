#include "tools/psoloc/run/config_options.h"

#include "core/config/config_presets.h"
#include "core/config/config_schema.h"
#include "core/config/config_validation.h"
#include "core/io/localizer_config_yaml.h"
#include "tools/psoloc/run/command_error.h"
#include "tools/psoloc/run/number_option.h"

namespace psoloc {

void add_config_options(CLI::App& command, ConfigOptions& options) {
  command.add_option("--preset", options.preset, "Base configuration")
      ->check(CLI::IsMember(config_preset_names()))
      ->capture_default_str();
  command.add_option("--config", options.config_path, "Config YAML; overrides the preset")
      ->check(CLI::ExistingFile);
  command.add_option("--optimizer", options.optimizer, "Optimizer")
      ->check(CLI::IsMember(find_config_row("optimizer.kind")->choices));
  command.add_flag("--no-alm", options.no_alm, "Disable the ALM integrity check (vanilla runs)");
  command.add_option("--seed", options.seed, "Random seed (same seed, same poses)")
      ->check(whole_number_of<uint64_t>());
}

LocalizerConfig resolve_config(const ConfigOptions& options) {
  Result<LocalizerConfig> preset = preset_config(options.preset);
  if (!preset.ok()) throw CommandError("--preset: " + preset.error());
  LocalizerConfig config = *preset;
  if (!options.config_path.empty()) {
    Result<LocalizerConfig> loaded = load_localizer_config(options.config_path, config);
    if (!loaded.ok()) throw CommandError(loaded.error());
    config = *loaded;
  }
  if (!options.optimizer.empty()) {
    const ConfigValue kind{options.optimizer};
    if (Status s = find_config_row("optimizer.kind")->set(config, kind); !s.ok()) {
      throw CommandError("--optimizer: " + s.error());
    }
  }
  if (options.no_alm) config.alm.enabled = false;
  if (options.seed) config.seed = *options.seed;
  if (Status s = validate(config); !s.ok()) throw CommandError("config: " + s.error());
  return config;
}

}  // namespace psoloc
