#include "tools/psoloc/run/config_options.h"

#include "core/io/localizer_config_yaml.h"
#include "tools/psoloc/run/command_error.h"
#include "tools/psoloc/run/number_option.h"

namespace psoloc {

void add_config_options(CLI::App& command, ConfigOptions& options) {
  command.add_option("--preset", options.preset, "Base configuration")
      ->check(CLI::IsMember({"default", "paper", "room", "building"}))
      ->capture_default_str();
  command.add_option("--config", options.config_path, "Config YAML; overrides the preset")
      ->check(CLI::ExistingFile);
  command.add_option("--optimizer", options.optimizer, "Optimizer")
      ->check(CLI::IsMember({"pso", "ga", "geo", "odometry", "mcl"}));
  command.add_flag("--no-alm", options.no_alm, "Disable the ALM integrity check (vanilla runs)");
  command.add_option("--seed", options.seed, "Random seed (same seed, same poses)")
      ->check(whole_number_of<uint64_t>());
}

LocalizerConfig resolve_config(const ConfigOptions& options) {
  LocalizerConfig config = options.preset == "paper"      ? paper_preset()
                           : options.preset == "room"     ? room_preset()
                           : options.preset == "building" ? building_preset()
                                                          : default_preset();
  if (!options.config_path.empty()) {
    Result<LocalizerConfig> loaded = load_localizer_config(options.config_path, config);
    if (!loaded.ok()) throw CommandError(loaded.error());
    config = *loaded;
  }
  if (!options.optimizer.empty()) {
    Result<OptimizerKind> kind = parse_optimizer_kind(options.optimizer);
    if (!kind.ok()) throw CommandError(kind.error());
    config.optimizer.kind = *kind;
  }
  if (options.no_alm) config.alm.enabled = false;
  if (options.seed) config.seed = *options.seed;
  if (Status s = validate(config); !s.ok()) throw CommandError("config: " + s.error());
  return config;
}

}  // namespace psoloc
