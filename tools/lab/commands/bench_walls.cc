// `psoloc-lab bench walls`: wall maps built from data vs grids from the same log
// (walls/walls_bench.h); writes DIR/walls.md.

#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>

#include "tools/lab/commands/bench_group.h"
#include "tools/lab/walls/walls_bench.h"
#include "tools/psoloc/run/command_error.h"
#include "tools/psoloc/run/number_option.h"

namespace psoloc {

namespace {

struct BenchWallsOptions {
  WallsBenchOptions bench;
  std::string data_dir = "../shared/data";
  std::string out_dir = "bench-walls";
  bool quiet = false;
};

void run_bench_walls(BenchWallsOptions& options) {
  options.bench.data_dir = options.data_dir;
  options.bench.out_dir = options.out_dir;
  options.bench.progress = options.quiet ? nullptr : stdout;
  options.bench.command_line =
      "psoloc-lab bench walls --data " + options.data_dir + " --out " + options.out_dir;
  for (const std::string& log : options.bench.logs) options.bench.command_line += " --log " + log;
  if (options.bench.max_scans > 0) {
    options.bench.command_line += " --max-scans " + std::to_string(options.bench.max_scans);
  }
  Result<WallsBenchSummary> summary = run_walls_bench(options.bench);
  if (!summary.ok()) throw CommandError(summary.error());
  std::printf("wrote %s: %s\n", summary->report_path.c_str(),
              summary->target_met ? "target met on every log" : "target NOT met on every log");
}

}  // namespace

void add_bench_walls_subcommand(CLI::App& bench) {
  auto options = std::make_shared<BenchWallsOptions>();
  CLI::App* command = bench.add_subcommand(
      "walls", "Wall maps built from data vs grids from the same log, default configuration");
  command->add_option("--data", options->data_dir, "The shared data directory")
      ->capture_default_str();
  command->add_option("--out", options->out_dir, "Output directory (walls.md)")
      ->capture_default_str();
  command->add_option("--log", options->bench.logs, "Logs to run (default: all four)")
      ->check(CLI::IsMember({"intel", "aces", "mit-csail", "fr079"}));
  command->add_option("--max-scans", options->bench.max_scans, "Raw scans per log (0 = all)")
      ->check(whole_number_of<size_t>());
  command->add_flag("--quiet", options->quiet, "No progress lines");
  command->callback([options] { run_bench_walls(*options); });
}

}  // namespace psoloc
