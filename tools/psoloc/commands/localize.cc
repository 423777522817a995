// `psoloc localize`: offline global localization of a recorded log against a map,
// with no server. Same pipeline as `psoloc replay` (run/log_run.h).

#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>

#include "core/io/carmen_log.h"
#include "core/io/map_file.h"
#include "core/localize/make_localizer.h"
#include "tools/psoloc/commands/command_error.h"
#include "tools/psoloc/commands/commands.h"
#include "tools/psoloc/run/config_options.h"
#include "tools/psoloc/run/log_run.h"

namespace psoloc {

namespace {

struct LocalizeOptions {
  std::string map_path;
  std::string log_path;
  std::string out_path;
  std::string report_path;
  bool all = false;
  bool per_scan = false;
  size_t max_scans = 0;
  ConfigOptions config;
};

void run_localize(const LocalizeOptions& options) {
  const LocalizerConfig config = resolve_config(options.config);
  Result<Map> map = load_map(options.map_path);
  if (!map.ok()) throw CommandError(map.error());
  CarmenReadOptions read_options;
  read_options.max_scans = options.max_scans;
  Result<CarmenLog> log = read_carmen_log(options.log_path, read_options);
  if (!log.ok()) throw CommandError(log.error());
  Result<std::unique_ptr<Localizer>> localizer = make_localizer(*map, config);
  if (!localizer.ok()) throw CommandError(localizer.error());

  const LogRun run = run_log(**localizer, *log);
  RunOutputs outputs;
  if (!options.out_path.empty()) outputs.tum_path = options.out_path;
  if (!options.report_path.empty()) outputs.report_path = options.report_path;
  outputs.include_unverified = options.all;
  if (Status s = write_run_outputs(run, outputs); !s.ok()) throw CommandError(s.error());
  print_run_summary(run, stdout, options.per_scan);
}

}  // namespace

void add_localize_command(CLI::App& app) {
  auto options = std::make_shared<LocalizeOptions>();
  CLI::App* command =
      app.add_subcommand("localize", "Localize a recorded CARMEN log against a map, offline");
  command->add_option("--map", options->map_path, "Map YAML (wall map or map_server grid)")
      ->required()
      ->check(CLI::ExistingFile);
  command->add_option("--log", options->log_path, "CARMEN log (.log, .clf, .gz, .xz)")
      ->required()
      ->check(CLI::ExistingFile);
  command->add_option("--out", options->out_path, "Write the trajectory as TUM");
  command->add_option("--report", options->report_path, "Write one CSV row per scan");
  command->add_flag("--all", options->all, "Also write UNVERIFIED poses to --out");
  command->add_flag("--per-scan", options->per_scan, "Print one line per scan");
  command->add_option("--max-scans", options->max_scans, "Only the first N scans");
  add_config_options(*command, options->config);
  command->callback([options] { run_localize(*options); });
}

}  // namespace psoloc
