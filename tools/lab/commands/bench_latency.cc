// `psoloc-lab bench latency`: end-to-end latency over loopback (scan sent to pose
// received, through the client SDK) against the offline compute time of the same
// scans with the same config (issue 3; tools/lab/load/latency_bench.h).

#include <CLI/CLI.hpp>

#include <cstdio>
#include <fstream>
#include <memory>
#include <string>

#include "tools/lab/commands/bench_group.h"
#include "tools/lab/load/bench_flags.h"
#include "tools/lab/load/latency_bench.h"
#include "tools/psoloc/run/command_error.h"

namespace psoloc {
namespace {

struct LatencyOptions {
  NetBenchFlags flags;
  size_t scans = 200;
  std::string out_path;
  double target_gap_ms = 1.0;
};

void write_csv(const LatencyBenchReport& report, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw CommandError("--out: cannot write '" + path + "'");
  out << "index,latency_ms,offline_ms,server_compute_ms,status,same_as_offline\n";
  for (const LatencyRow& row : report.rows) {
    out << row.index << ',' << row.latency_ms << ',' << row.offline_ms << ','
        << row.server_compute_ms << ',' << row.status << ',' << (row.same_as_offline ? 1 : 0)
        << '\n';
  }
  if (!out) throw CommandError("--out: writing '" + path + "' failed");
}

void run(const LatencyOptions& options) {
  LatencyBenchParams params;
  params.scans = options.scans;
  params.config = resolve_config(options.flags.config);
  params.seed = options.flags.config.seed.value_or(1);
  std::unique_ptr<BenchTarget> target = open_bench_target(options.flags);
  params.map_name = target->map_name();
  std::printf("bench latency: %zu scans of a simulated robot (bundled workspace), seed %llu, %s\n",
              params.scans, static_cast<unsigned long long>(params.seed),
              describe(*target).c_str());
  Result<LatencyBenchReport> report = run_latency_bench(target->client(), params);
  if (!report.ok()) throw CommandError(report.error());
  std::printf("end-to-end latency  %s\n", to_string(report->latency).c_str());
  std::printf("offline compute     %s\n", to_string(report->offline).c_str());
  std::printf("server compute_ms   %s\n", to_string(report->server_compute).c_str());
  const bool met = report->p50_gap_ms <= options.target_gap_ms;
  std::printf("p50 gap (latency - offline): %.3f ms (target <= %.1f ms: %s)\n", report->p50_gap_ms,
              options.target_gap_ms, met ? "met" : "missed");
  std::printf("estimates equal to the offline run: %zu of %zu\n",
              report->rows.size() - report->mismatches, report->rows.size());
  if (!options.out_path.empty()) write_csv(*report, options.out_path);
  if (report->mismatches > 0) {
    throw CommandError(std::to_string(report->mismatches) +
                       " estimates differ from the offline run with the same seed and config");
  }
}

}  // namespace

void add_bench_latency_subcommand(CLI::App& bench) {
  auto options = std::make_shared<LatencyOptions>();
  CLI::App* command = bench.add_subcommand(
      "latency", "End-to-end latency over loopback vs offline compute of the same scans");
  add_net_bench_flags(*command, options->flags);
  command->add_option("--scans", options->scans, "Scans to time")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  command->add_option("--out", options->out_path, "Write one CSV row per scan");
  command->callback([options] { run(*options); });
}

}  // namespace psoloc
