// `psoloc localize`: a recorded CARMEN log against a map -> verified poses.
// Offline by default (the core in this process, --map is a map file); with
// --server the scans stream through a session on that server (--map names a map
// there). Both run the one run_log() pipeline (run/log_run.h) behind the core's
// Localizer interface, so the same config and seed give the same poses.

#include <CLI/CLI.hpp>

#include <unistd.h>

#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include "core/io/carmen_log.h"
#include "core/io/map_file.h"
#include "core/localize/make_localizer.h"
#include "remote/remote_localizer.h"
#include "tools/psoloc/commands/commands.h"
#include "tools/psoloc/run/command_error.h"
#include "tools/psoloc/run/config_options.h"
#include "tools/psoloc/run/log_run.h"
#include "tools/psoloc/run/number_option.h"
#include "tools/psoloc/run/progress.h"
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

// Ctrl-C during a run: the first one stops it after the scan in progress, so the
// outputs get what was received and a remote session is closed; the handler then
// falls back to the default, so a second Ctrl-C ends the program at once.
std::atomic<bool> g_interrupted{false};
static_assert(std::atomic<bool>::is_always_lock_free, "set from a signal handler");

void on_interrupt(int /*signal*/) {
  g_interrupted.store(true);
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
}

// Installs on_interrupt for one run; restores the previous handlers after it.
class InterruptScope {
 public:
  InterruptScope() {
    g_interrupted.store(false);
    previous_int_ = std::signal(SIGINT, on_interrupt);
    previous_term_ = std::signal(SIGTERM, on_interrupt);
  }
  ~InterruptScope() {
    std::signal(SIGINT, previous_int_);
    std::signal(SIGTERM, previous_term_);
  }
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;

 private:
  void (*previous_int_)(int) = SIG_DFL;
  void (*previous_term_)(int) = SIG_DFL;
};

// What the command shows while it runs: --per-scan lines as each estimate arrives,
// and on a terminal a progress bar on stderr (scans done, rate, ETA), redrawn below
// the lines.
RunOptions live_display(const LocalizeOptions& options, const CarmenLog& log,
                        std::shared_ptr<Progress>* progress) {
  *progress =
      std::make_shared<Progress>("localize", log.scans.size(), stderr, isatty(fileno(stderr)) == 1);
  RunOptions run_options;
  run_options.stop = &g_interrupted;
  run_options.on_progress = [bar = *progress](size_t, size_t) { bar->tick(); };
  if (options.per_scan) {
    print_scan_header(stdout);
    std::fflush(stdout);
    run_options.on_outcome = [bar = *progress](const ScanOutcome& outcome) {
      bar->clear_line();
      print_scan_line(outcome, stdout);
      std::fflush(stdout);  // each line as its estimate arrives, also into a pipe
    };
  }
  return run_options;
}

LogRun run_offline(const LocalizeOptions& options, const LocalizerConfig& config,
                   const CarmenLog& log, const RunOptions& run_options) {
  Result<Map> map = load_map(options.map);
  if (!map.ok()) throw CommandError(map.error());
  Result<std::unique_ptr<Localizer>> localizer = make_localizer(*map, config);
  if (!localizer.ok()) throw CommandError(localizer.error());
  return run_log(**localizer, log, run_options);
}

LogRun run_remote(const LocalizeOptions& options, const LocalizerConfig& config,
                  const CarmenLog& log, RunOptions run_options) {
  const double rate = parse_rate(options.rate);
  std::unique_ptr<client::Client> client = connect_client(options.server);
  RemoteLocalizerOptions remote_options;
  remote_options.close_on_destroy = !options.keep_session;
  Result<std::unique_ptr<RemoteLocalizer>> localizer =
      RemoteLocalizer::create(*client, options.map, config, remote_options);
  if (!localizer.ok()) throw CommandError(localizer.error());
  std::fprintf(stderr, "session %s on map '%s'\n", (*localizer)->session_id().c_str(),
               options.map.c_str());
  run_options.rate = rate;
  LogRun run = run_log(**localizer, log, run_options);
  if (!(*localizer)->error().ok()) throw CommandError((*localizer)->error().error());
  if (run.interrupted && !options.keep_session) {
    std::fprintf(stderr, "interrupted: closing session %s\n", (*localizer)->session_id().c_str());
  }
  return run;  // the localizer's destructor closes the session (unless --keep-session)
}

void run_localize(const LocalizeOptions& options) {
  const LocalizerConfig config = resolve_config(options.config);
  CarmenReadOptions read_options;
  read_options.max_scans = options.max_scans;
  Result<CarmenLog> log = read_carmen_log(options.log_path, read_options);
  if (!log.ok()) throw CommandError(log.error());

  const bool remote = options.server_option->count() > 0;
  std::shared_ptr<Progress> progress;
  LogRun run;
  {
    InterruptScope interrupt;
    const RunOptions run_options = live_display(options, *log, &progress);
    run = remote ? run_remote(options, config, *log, run_options)
                 : run_offline(options, config, *log, run_options);
  }
  progress->finish();

  RunOutputs outputs;
  if (!options.out_path.empty()) outputs.tum_path = options.out_path;
  if (!options.report_path.empty()) outputs.report_path = options.report_path;
  outputs.include_unverified = options.all;
  if (Status s = write_run_outputs(run, outputs); !s.ok()) throw CommandError(s.error());
  print_run_summary(run, stdout);
  // 128 + SIGINT, as a shell reports a program ended by Ctrl-C.
  std::fflush(stdout);  // the summary before the interruption's line on stderr
  if (run.interrupted) throw CommandError("interrupted (Ctrl-C): wrote the scans received", 130);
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
  command->add_option(
      "--report", options->report_path,
      "Write one CSV row per scan, and its hypotheses beside it (R.csv -> R.hypotheses.csv)");
  command->add_flag("--all", options->all, "Also write UNVERIFIED poses to --out");
  command->add_flag("--per-scan", options->per_scan, "Print one line per scan");
  command->add_option("--max-scans", options->max_scans, "Only the first N scans")
      ->check(whole_number_of<size_t>());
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
