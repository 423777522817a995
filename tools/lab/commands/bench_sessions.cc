// `psoloc-lab bench sessions`: what N open sessions cost a server on one map, in
// memory and CreateSession time (issue 11: 100 building sessions on Intel in
// <= 300 MB, CreateSession <= 20 ms once the map is prepared).
// tools/lab/load/open_sessions.h has the machinery.

#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "core/io/map_file.h"
#include "remote/client_config.h"
#include "tools/lab/commands/bench_group.h"
#include "tools/lab/load/bench_flags.h"
#include "tools/lab/load/open_sessions.h"
#include "tools/lab/load/process_rss.h"
#include "tools/psoloc/run/command_error.h"

namespace psoloc {
namespace {

struct SessionsOptions {
  NetBenchFlags flags;
  size_t sessions = 100;
  std::string map_path;  // empty: the bundled workspace
  int server_pid = 0;    // with --server: read that process's RSS
};

void run(const SessionsOptions& options) {
  std::optional<Map> map;
  if (!options.map_path.empty()) {
    Result<Map> loaded = load_map(options.map_path);
    if (!loaded.ok()) throw CommandError("--map: " + loaded.error());
    map = std::move(loaded).value();
  }
  NetBenchFlags flags = options.flags;
  flags.in_process.max_sessions = std::max(flags.in_process.max_sessions, options.sessions);
  std::unique_ptr<BenchTarget> target = open_bench_target(flags, map ? &*map : nullptr);
  OpenSessionsParams params;
  params.sessions = options.sessions;
  params.map_name = target->map_name();
  params.seed = options.flags.config.seed.value_or(1);
  params.config = to_client(resolve_config(options.flags.config));
  if (target->in_process() || options.server_pid > 0) {
    const pid_t pid = target->in_process() ? 0 : static_cast<pid_t>(options.server_pid);
    params.read_rss_kib = [pid] { return read_rss_kib(pid); };
  }
  std::printf("bench sessions: %zu sessions on %s, %s%s\n", options.sessions,
              options.map_path.empty() ? "the bundled workspace" : options.map_path.c_str(),
              describe(*target).c_str(),
              params.read_rss_kib ? "" : " (no --server-pid: RSS not measured)");
  Result<OpenSessionsReport> report = run_open_sessions(target->client(), params);
  if (!report.ok()) throw CommandError(report.error());
  std::printf("%s\n", summary_line(*report).c_str());
}

}  // namespace

void add_bench_sessions_subcommand(CLI::App& bench) {
  auto options = std::make_shared<SessionsOptions>();
  CLI::App* command = bench.add_subcommand(
      "sessions", "Open N sessions on one map: CreateSession time and server RSS per session");
  add_net_bench_flags(*command, options->flags);
  command->add_option("--sessions", options->sessions, "Sessions to open")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  command->add_option("--map", options->map_path,
                      "Map file (map_server YAML or wall-map YAML); default: the bundled room");
  command->add_option("--server-pid", options->server_pid,
                      "With --server on this host: read that process's RSS");
  command->callback([options] { run(*options); });
}

}  // namespace psoloc
