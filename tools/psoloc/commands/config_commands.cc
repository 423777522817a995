// `psoloc config schema|dump`: the configuration reference and the effective
// configuration as a YAML file that reads back.

#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>

#include "core/io/localizer_config_yaml.h"
#include "tools/psoloc/commands/commands.h"
#include "tools/psoloc/run/config_options.h"
#include "tools/psoloc/run/config_reference.h"

namespace psoloc {

void add_config_command(CLI::App& app) {
  CLI::App* config = app.add_subcommand("config", "The configuration keys and their values");
  config->require_subcommand(1);

  auto markdown = std::make_shared<bool>(false);
  CLI::App* schema = config->add_subcommand(
      "schema", "Every key: type, unit, range, default per preset, doc (docs/config.md)");
  schema->add_flag("--markdown", *markdown, "Markdown tables (the text of docs/config.md)");
  schema->callback([markdown] {
    const std::string text = *markdown ? config_reference_markdown() : config_reference_text();
    std::fputs(text.c_str(), stdout);
  });

  auto options = std::make_shared<ConfigOptions>();
  CLI::App* dump = config->add_subcommand(
      "dump", "The effective configuration (preset, --config, flags) as YAML, every key");
  add_config_options(*dump, *options);
  dump->callback([options] { std::fputs(to_yaml(resolve_config(*options)).c_str(), stdout); });
}

}  // namespace psoloc
