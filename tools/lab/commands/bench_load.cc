// `psoloc-lab bench load`: N simulated robots streaming open-loop at the LIDAR rate
// against one server (issues 3 and 6; tools/lab/load/load_run.h). --ramp raises
// N until p99 passes the limit and reports the knee.

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "server/convert/config_convert.h"
#include "tools/lab/commands/bench_group.h"
#include "tools/lab/load/bench_flags.h"
#include "tools/lab/load/load_ramp.h"
#include "tools/lab/load/load_run.h"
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
};

void write_csv(const std::vector<LoadReport>& steps, double p99_limit_ms, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw CommandError("--out: cannot write '" + path + "'");
  out << "sessions,hz,duration_s,sent,answered,dropped,sdk_coalesced,lost,errors,"
         "counter_mismatches,p50_ms,p90_ms,p99_ms,max_ms,server_compute_p50_ms,"
         "max_send_lag_ms,late_sends,localized,sustained\n";
  for (const LoadReport& r : steps) {
    out << r.sessions << ',' << r.hz << ',' << r.duration_s << ',' << r.sent << ',' << r.answered
        << ',' << r.dropped << ',' << r.coalesced << ',' << r.lost << ',' << r.error_count << ','
        << r.counter_mismatches << ',' << r.latency.p50_ms << ',' << r.latency.p90_ms << ','
        << r.latency.p99_ms << ',' << r.latency.max_ms << ',' << r.server_compute.p50_ms << ','
        << r.max_send_lag_ms << ',' << r.late_sends << ',' << r.localized << ','
        << (r.sustained(p99_limit_ms) ? 1 : 0) << '\n';
  }
  if (!out) throw CommandError("--out: writing '" + path + "' failed");
}

void print_step(const LoadReport& report, double p99_limit_ms) {
  std::printf("%s -> %s\n", summary_line(report).c_str(),
              report.sustained(p99_limit_ms) ? "sustained" : "NOT sustained");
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
  params.config = to_proto(resolve_config(options.flags.config));
  const std::vector<size_t> counts =
      options.ramp ? ramp_session_counts(options.ramp_max) : std::vector<size_t>{options.sessions};
  if (counts.empty()) throw CommandError("--ramp-max is 0, must be >= 1");
  NetBenchFlags flags = options.flags;
  flags.in_process.max_sessions = std::max(flags.in_process.max_sessions, counts.back());
  std::unique_ptr<BenchTarget> target = open_bench_target(flags);
  params.map_name = target->map_name();
  std::printf("bench load: %s, %.2f Hz, %.0f s per run (first %.0f s not in the latency), %s\n",
              options.ramp ? "ramp" : (std::to_string(options.sessions) + " sessions").c_str(),
              options.hz, options.duration_s, options.warmup_s, describe(*target).c_str());
  std::vector<LoadReport> steps;
  for (size_t n : counts) {
    params.sessions = n;
    Result<LoadReport> report = run_load(target->client(), params);
    if (!report.ok()) throw CommandError(report.error());
    print_step(*report, options.p99_limit_ms);
    steps.push_back(std::move(*report));
    if (options.ramp && !steps.back().sustained(options.p99_limit_ms)) break;
  }
  if (!options.out_path.empty()) write_csv(steps, options.p99_limit_ms, options.out_path);
  uint64_t lost = 0;
  for (const LoadReport& step : steps) lost += step.lost;
  if (options.ramp) {
    const RampKnee knee = find_knee(steps, options.p99_limit_ms);
    std::printf("knee: %s sessions sustained at %.2f Hz with p99 <= %.0f ms and nothing lost",
                knee.sustained_sessions ? std::to_string(*knee.sustained_sessions).c_str() : "no",
                options.hz, options.p99_limit_ms);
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
  command->callback([options] { run(*options); });
}

}  // namespace psoloc
