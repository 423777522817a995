// `psoloc-lab bench load`: N robots streaming open-loop at the LIDAR rate against
// one server (issues 3 and 6; tools/lab/load/load_run.h). By default simulated
// robots in the bundled room; with --map and --log every robot replays the recorded
// log on that map from its own offset (issue 11: the knee on a building map).
// --ramp raises N until p99 passes the limit and reports the knee; the peak RSS
// of the server (this process, or --server-pid) is reported per run.

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "core/io/carmen_log.h"
#include "core/io/map_file.h"
#include "remote/client_config.h"
#include "tools/lab/commands/bench_group.h"
#include "tools/lab/load/bench_flags.h"
#include "tools/lab/load/load_ramp.h"
#include "tools/lab/load/load_run.h"
#include "tools/lab/load/process_rss.h"
#include "tools/psoloc/run/command_error.h"

namespace psoloc {
namespace {

struct LoadOptions {
  NetBenchFlags flags;
  size_t sessions = 10;
  double hz = 6.25;
  double duration_s = 20.0;
  double warmup_s = 2.0;
  bool ramp = false;
  size_t ramp_max = 400;
  double p99_limit_ms = 50.0;
  std::string out_path;
  std::string map_path;  // with log_path: robots replay the log on this map
  std::string log_path;
  int server_pid = 0;  // 0: the in-process server (this process)
};

// The peak RSS seen by the run's monitor, KiB (0 when it could not be read).
struct RssPeak {
  uint64_t max_kib = 0;
  std::string error;
};

void write_csv(const std::vector<LoadReport>& steps, const std::vector<RssPeak>& peaks,
               double p99_limit_ms, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw CommandError("--out: cannot write '" + path + "'");
  out << "sessions,hz,duration_s,sent,answered,dropped,sdk_coalesced,lost,errors,"
         "counter_mismatches,p50_ms,p90_ms,p99_ms,max_ms,server_compute_p50_ms,"
         "max_send_lag_ms,late_sends,localized,sustained,rss_max_mib\n";
  for (size_t i = 0; i < steps.size(); ++i) {
    const LoadReport& r = steps[i];
    out << r.sessions << ',' << r.hz << ',' << r.duration_s << ',' << r.sent << ',' << r.answered
        << ',' << r.dropped << ',' << r.coalesced << ',' << r.lost << ',' << r.error_count << ','
        << r.counter_mismatches << ',' << r.latency.p50_ms << ',' << r.latency.p90_ms << ','
        << r.latency.p99_ms << ',' << r.latency.max_ms << ',' << r.server_compute.p50_ms << ','
        << r.max_send_lag_ms << ',' << r.late_sends << ',' << r.localized << ','
        << (r.sustained(p99_limit_ms) ? 1 : 0) << ','
        << static_cast<double>(peaks[i].max_kib) / 1024.0 << '\n';
  }
  if (!out) throw CommandError("--out: writing '" + path + "' failed");
}

void print_step(const LoadReport& report, const RssPeak& rss, double p99_limit_ms) {
  std::printf("%s; server RSS max %.1f MiB -> %s\n", summary_line(report).c_str(),
              static_cast<double>(rss.max_kib) / 1024.0,
              report.sustained(p99_limit_ms) ? "sustained" : "NOT sustained");
  if (!rss.error.empty()) std::printf("  rss: %s\n", rss.error.c_str());
  for (const std::string& e : report.errors) std::printf("  error: %s\n", e.c_str());
  if (report.counter_mismatches > 0) {
    std::printf("  %llu sessions' GetSession counters disagree with the client's tally\n",
                static_cast<unsigned long long>(report.counter_mismatches));
  }
  std::fflush(stdout);
}

void run(const LoadOptions& options) {
  LoadRunParams params;
  params.hz = options.hz;
  params.duration_s = options.duration_s;
  params.warmup_s = options.warmup_s;
  params.seed = options.flags.config.seed.value_or(1);
  params.config = to_client(resolve_config(options.flags.config));
  const std::vector<size_t> counts =
      options.ramp ? ramp_session_counts(options.ramp_max) : std::vector<size_t>{options.sessions};
  if (counts.empty()) throw CommandError("--ramp-max is 0, must be >= 1");
  NetBenchFlags flags = options.flags;
  flags.in_process.max_sessions = std::max(flags.in_process.max_sessions, counts.back());
  std::optional<Map> map;
  std::string robots = "simulated robots in the bundled room";
  if (!options.map_path.empty()) {
    Result<Map> loaded = load_map(options.map_path);
    if (!loaded.ok()) throw CommandError("--map: " + loaded.error());
    map = std::move(loaded).value();
    Result<CarmenLog> log = read_carmen_log(options.log_path);
    if (!log.ok()) throw CommandError("--log: " + log.error());
    Result<std::shared_ptr<const RobotTrack>> track = RobotTrack::from_log(*log);
    if (!track.ok()) throw CommandError("--log " + options.log_path + ": " + track.error());
    params.track = std::move(track).value();
    robots = "robots replaying " + options.log_path + " (" + std::to_string(log->scans.size()) +
             " scans, forward and back) on " + options.map_path;
  }
  if (options.server_pid == 0 && flags.server_option != nullptr &&
      flags.server_option->count() > 0) {
    std::printf("bench load: an external server without --server-pid: RSS not measured\n");
  }
  std::unique_ptr<BenchTarget> target = open_bench_target(flags, map ? &*map : nullptr);
  params.map_name = target->map_name();
  std::printf("bench load: %s, %.2f Hz, %.0f s per run (first %.0f s not in the latency), %s, %s\n",
              options.ramp ? "ramp" : (std::to_string(options.sessions) + " sessions").c_str(),
              options.hz, options.duration_s, options.warmup_s, robots.c_str(),
              describe(*target).c_str());
  const bool measure_rss = target->in_process() || options.server_pid > 0;
  params.monitor_period_s = measure_rss ? 0.5 : 0.0;
  std::vector<LoadReport> steps;
  std::vector<RssPeak> peaks;
  for (size_t n : counts) {
    params.sessions = n;
    RssPeak peak;
    std::mutex peak_mutex;
    const LoadMonitor monitor = [&](const LoadProgress&) {
      if (!measure_rss) return;
      Result<uint64_t> rss = read_rss_kib(static_cast<pid_t>(options.server_pid));
      std::lock_guard lock(peak_mutex);
      if (rss.ok()) {
        peak.max_kib = std::max(peak.max_kib, *rss);
      } else {
        peak.error = rss.error();
      }
    };
    Result<LoadReport> report = run_load(target->client(), params, monitor);
    if (!report.ok()) throw CommandError(report.error());
    print_step(*report, peak, options.p99_limit_ms);
    steps.push_back(std::move(*report));
    peaks.push_back(peak);
    if (options.ramp && !steps.back().sustained(options.p99_limit_ms)) break;
  }
  if (!options.out_path.empty()) write_csv(steps, peaks, options.p99_limit_ms, options.out_path);
  uint64_t lost = 0;
  for (const LoadReport& step : steps) lost += step.lost;
  if (options.ramp) {
    const RampKnee knee = find_knee(steps, options.p99_limit_ms);
    std::printf("knee: %s sessions sustained at %.2f Hz with p99 <= %.0f ms and nothing lost",
                knee.sustained_sessions ? std::to_string(*knee.sustained_sessions).c_str() : "no",
                options.hz, options.p99_limit_ms);
    for (size_t i = 0; knee.sustained_sessions && i < steps.size(); ++i) {
      if (steps[i].sessions != *knee.sustained_sessions) continue;
      std::printf(" (p50 %.2f ms, p99 %.2f ms, server RSS max %.1f MiB)", steps[i].latency.p50_ms,
                  steps[i].latency.p99_ms, static_cast<double>(peaks[i].max_kib) / 1024.0);
    }
    if (knee.first_failed) {
      std::printf("; %zu sessions were not\n", *knee.first_failed);
    } else {
      std::printf("; the ramp stopped at --ramp-max %zu without reaching the knee\n",
                  options.ramp_max);
    }
  }
  if (lost > 0) {
    throw CommandError(std::to_string(lost) +
                       " scans went unanswered without being reported as dropped");
  }
}

}  // namespace

void add_bench_load_subcommand(CLI::App& bench) {
  auto options = std::make_shared<LoadOptions>();
  CLI::App* command = bench.add_subcommand(
      "load", "N simulated robots streaming at the LIDAR rate against one server");
  add_net_bench_flags(*command, options->flags);
  command->add_option("--sessions", options->sessions, "Robots streaming at once")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  command->add_option("--hz", options->hz, "Scans per second per robot (paper: 6.25)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  command->add_option("--duration", options->duration_s, "Seconds of streaming per run")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  command
      ->add_option("--warmup", options->warmup_s,
                   "Seconds at the start left out of the latency percentiles")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  command->add_flag("--ramp", options->ramp,
                    "Ramp the sessions 10, 20, 40, 60, ... until not sustained; report the knee");
  command->add_option("--ramp-max", options->ramp_max, "Most sessions the ramp tries")
      ->capture_default_str();
  command->add_option("--p99-limit", options->p99_limit_ms, "Sustained means p99 <= this, ms")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  command->add_option("--out", options->out_path, "Write one CSV row per run");
  CLI::Option* map = command->add_option(
      "--map", options->map_path,
      "Map file (map_server YAML or wall-map YAML) the robots replaying --log run on");
  CLI::Option* log = command->add_option(
      "--log", options->log_path,
      "CARMEN log (.clf, .gz, .xz) every robot replays on --map, each from its own offset");
  map->needs(log);
  log->needs(map);
  command->add_option("--server-pid", options->server_pid,
                      "With --server on this host: read that process's RSS");
  command->callback([options] { run(*options); });
}

}  // namespace psoloc
