// `psoloc replay`: streams a recorded CARMEN log through a server session and writes
// the same outputs as `psoloc localize`, through the same run_log() pipeline: only
// the Localizer differs (RemoteLocalizer, lockstep over the SDK).

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include "core/io/carmen_log.h"
#include "server/convert/config_convert.h"
#include "tools/psoloc/commands/command_error.h"
#include "tools/psoloc/commands/commands.h"
#include "tools/psoloc/run/config_options.h"
#include "tools/psoloc/run/log_run.h"
#include "tools/psoloc/run/remote_localizer.h"
#include "tools/psoloc/run/server_options.h"

namespace psoloc {
namespace {

struct ReplayOptions {
  ConnectionOptions server;
  std::string map;
  std::string log_path;
  std::string out_path;
  std::string report_path;
  bool all = false;
  bool per_scan = false;
  bool keep_session = false;
  size_t max_scans = 0;
  std::string rate = "max";
  ConfigOptions config;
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

void run_replay(const ReplayOptions& options) {
  const double rate = parse_rate(options.rate);
  const v1::SessionConfig config = to_proto(resolve_config(options.config));
  CarmenReadOptions read_options;
  read_options.max_scans = options.max_scans;
  Result<CarmenLog> log = read_carmen_log(options.log_path, read_options);
  if (!log.ok()) throw CommandError(log.error());

  std::unique_ptr<client::Client> client = connect_client(options.server);
  RemoteLocalizerOptions remote_options;
  remote_options.close_on_destroy = !options.keep_session;
  Result<std::unique_ptr<RemoteLocalizer>> localizer =
      RemoteLocalizer::create(*client, options.map, config, remote_options);
  if (!localizer.ok()) throw CommandError(localizer.error());
  std::fprintf(stderr, "session %s on map '%s'\n", (*localizer)->session_id().c_str(),
               options.map.c_str());

  RunOptions run_options;
  run_options.rate = rate;
  const LogRun run = run_log(**localizer, *log, run_options);
  if (!(*localizer)->error().ok()) throw CommandError((*localizer)->error().error());

  RunOutputs outputs;
  if (!options.out_path.empty()) outputs.tum_path = options.out_path;
  if (!options.report_path.empty()) outputs.report_path = options.report_path;
  outputs.include_unverified = options.all;
  if (Status s = write_run_outputs(run, outputs); !s.ok()) throw CommandError(s.error());
  print_run_summary(run, stdout, options.per_scan);
}

}  // namespace

void add_replay_command(CLI::App& app) {
  auto options = std::make_shared<ReplayOptions>();
  CLI::App* command = app.add_subcommand(
      "replay", "Stream a recorded CARMEN log through a server session (same outputs as localize)");
  add_server_options(*command, options->server);
  command->add_option("--map", options->map, "Map name on the server")->required();
  command->add_option("--log", options->log_path, "CARMEN log (.log, .clf, .gz, .xz)")
      ->required()
      ->check(CLI::ExistingFile);
  command->add_option("--out", options->out_path, "Write the trajectory as TUM");
  command->add_option("--report", options->report_path, "Write one CSV row per scan");
  command->add_flag("--all", options->all, "Also write UNVERIFIED poses to --out");
  command->add_flag("--per-scan", options->per_scan, "Print one line per scan");
  command->add_option("--max-scans", options->max_scans, "Only the first N scans");
  command->add_option("--rate", options->rate, "Pacing: 1.0 = the log's own rate, 'max' = no pause")
      ->capture_default_str();
  command->add_flag("--keep-session", options->keep_session, "Leave the session open at the end");
  add_config_options(*command, options->config);
  command->callback([options] { run_replay(*options); });
}

}  // namespace psoloc
