// `psoloc localize`: a recorded CARMEN log against a map -> verified poses.
// Offline by default (the core in this process, --map is a map file); with
// --server the scans stream through a session on that server (--map names a map
// there). Both run the one run_log() pipeline (run/log_run.h) behind the core's
// Localizer interface, so the same config and seed give the same poses.

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include "core/io/carmen_log.h"
#include "core/io/map_file.h"
#include "core/localize/make_localizer.h"
#include "remote/remote_localizer.h"
#include "server/convert/config_convert.h"
#include "tools/psoloc/commands/commands.h"
#include "tools/psoloc/run/command_error.h"
#include "tools/psoloc/run/config_options.h"
#include "tools/psoloc/run/log_run.h"
#include "tools/psoloc/run/server_options.h"

namespace psoloc {

namespace {

struct LocalizeOptions {
  std::string map;  // a map file, or with --server the map's name on the server
  std::string log_path;
  std::string out_path;
  std::string report_path;
  bool all = false;
  bool per_scan = false;
  size_t max_scans = 0;
  ConfigOptions config;
  ConnectionOptions server;
  CLI::Option* server_option = nullptr;  // given: localize through that server
  std::string rate = "max";
  bool keep_session = false;
};

// "max" -> 0 (as fast as lockstep allows); else a positive factor of the log's rate.
double parse_rate(const std::string& text) {
  if (text == "max") return 0.0;
  char* end = nullptr;
  const double rate = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0' || !(rate > 0.0) || !std::isfinite(rate)) {
    throw CommandError("--rate is '" + text + "', expected a number > 0 or 'max'");
  }
  return rate;
}

LogRun run_offline(const LocalizeOptions& options, const LocalizerConfig& config,
                   const CarmenLog& log) {
  Result<Map> map = load_map(options.map);
  if (!map.ok()) throw CommandError(map.error());
  Result<std::unique_ptr<Localizer>> localizer = make_localizer(*map, config);
  if (!localizer.ok()) throw CommandError(localizer.error());
  return run_log(**localizer, log);
}

LogRun run_remote(const LocalizeOptions& options, const LocalizerConfig& config,
                  const CarmenLog& log) {
  const double rate = parse_rate(options.rate);
  std::unique_ptr<client::Client> client = connect_client(options.server);
  RemoteLocalizerOptions remote_options;
  remote_options.close_on_destroy = !options.keep_session;
  Result<std::unique_ptr<RemoteLocalizer>> localizer =
      RemoteLocalizer::create(*client, options.map, to_proto(config), remote_options);
  if (!localizer.ok()) throw CommandError(localizer.error());
  std::fprintf(stderr, "session %s on map '%s'\n", (*localizer)->session_id().c_str(),
               options.map.c_str());
  RunOptions run_options;
  run_options.rate = rate;
  LogRun run = run_log(**localizer, log, run_options);
  if (!(*localizer)->error().ok()) throw CommandError((*localizer)->error().error());
  return run;
}

void run_localize(const LocalizeOptions& options) {
  const LocalizerConfig config = resolve_config(options.config);
  CarmenReadOptions read_options;
  read_options.max_scans = options.max_scans;
  Result<CarmenLog> log = read_carmen_log(options.log_path, read_options);
  if (!log.ok()) throw CommandError(log.error());

  const bool remote = options.server_option->count() > 0;
  const LogRun run =
      remote ? run_remote(options, config, *log) : run_offline(options, config, *log);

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
  CLI::App* command = app.add_subcommand(
      "localize",
      "Localize a recorded CARMEN log against a map: offline, or through a server with --server");
  command
      ->add_option("--map", options->map,
                   "Map YAML (wall map or map_server grid); with --server, the map's name there")
      ->required();
  command->add_option("--log", options->log_path, "CARMEN log (.log, .clf, .gz, .xz)")
      ->required()
      ->check(CLI::ExistingFile);
  command->add_option("--out", options->out_path, "Write the trajectory as TUM");
  command->add_option("--report", options->report_path, "Write one CSV row per scan");
  command->add_flag("--all", options->all, "Also write UNVERIFIED poses to --out");
  command->add_flag("--per-scan", options->per_scan, "Print one line per scan");
  command->add_option("--max-scans", options->max_scans, "Only the first N scans");
  add_config_options(*command, options->config);
  add_server_options(*command, options->server);
  options->server_option = command->get_option("--server");
  options->server_option->description(
      "Localize through a session on this server (host:port) instead of in this process");
  command
      ->add_option("--rate", options->rate,
                   "With --server, pacing: 1.0 = the log's own rate, 'max' = no pause")
      ->capture_default_str()
      ->needs(options->server_option);
  command
      ->add_flag("--keep-session", options->keep_session,
                 "With --server, leave the session open at the end")
      ->needs(options->server_option);
  command->callback([options] {
    // Offline, --map is a file: refuse a missing one before reading the log.
    if (options->server_option->count() == 0) {
      if (const std::string bad = CLI::ExistingFile(options->map); !bad.empty()) {
        throw CommandError("--map: " + bad);
      }
    }
    run_localize(*options);
  });
}

}  // namespace psoloc
