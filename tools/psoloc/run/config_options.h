#pragma once

// The localizer options shared by `psoloc localize`, `session create` and `render`:
// --preset, --config, --optimizer, --no-alm, --seed. They resolve to one
// LocalizerConfig: preset, then the config file, then the flags.

#include <CLI/CLI.hpp>

#include <cstdint>
#include <optional>
#include <string>

#include "core/localize/localizer_config.h"

namespace psoloc {

struct ConfigOptions {
  std::string preset = "default";
  std::string config_path;
  std::string optimizer;  // empty = keep the preset's / file's choice
  bool no_alm = false;
  std::optional<uint64_t> seed;
};

// Registers the options on a subcommand; `options` must outlive parsing.
void add_config_options(CLI::App& command, ConfigOptions& options);

// Throws CommandError with a one-line cause on a bad file or value.
LocalizerConfig resolve_config(const ConfigOptions& options);

}  // namespace psoloc
