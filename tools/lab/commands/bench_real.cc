// `psoloc-lab bench real`: tracking and global localization on the public logs
// (real/real_bench.h); writes DIR/real.md.

#include <CLI/CLI.hpp>

#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>

#include "tools/lab/commands/bench_group.h"
#include "tools/lab/real/real_bench.h"
#include "tools/psoloc/run/command_error.h"
#include "tools/psoloc/run/number_option.h"

namespace psoloc {

namespace {

struct BenchRealOptions {
  RealBenchOptions bench;
  std::string data_dir = "../shared/data";
  std::string out_dir = "bench-real";
  bool quiet = false;
  bool no_tracking = false;
  bool no_global = false;
  std::string config_path;
};

void run_bench_real(BenchRealOptions& options) {
  options.bench.data_dir = options.data_dir;
  options.bench.out_dir = options.out_dir;
  options.bench.progress = options.quiet ? nullptr : stdout;
  options.bench.tracking = !options.no_tracking;
  options.bench.global = !options.no_global;
  if (!options.config_path.empty()) {
    std::ifstream in(options.config_path);
    std::stringstream text;
    text << in.rdbuf();
    options.bench.config_yaml = text.str();
  }
  Result<RealBenchSummary> summary = run_real_bench(options.bench);
  if (!summary.ok()) throw CommandError(summary.error());
  std::printf("wrote %s (%zu files) in %.1f s wall\n", summary->report_path.c_str(),
              summary->files.size(), summary->wall_s);
}

}  // namespace

void add_bench_real_subcommand(CLI::App& bench) {
  auto options = std::make_shared<BenchRealOptions>();
  CLI::App* command = bench.add_subcommand(
      "real", "Tracking and global localization on Intel and ACES (PSO-ALM, MCL, hybrid)");
  command->add_flag("--quick", options->bench.quick,
                    "A short slice of the Intel log and 3 global starts (CI, < 1 min)");
  command->add_option("--data", options->data_dir, "The shared data directory")
      ->capture_default_str();
  command->add_option("--out", options->out_dir, "Output directory (real.md, real/*.svg, CSV)")
      ->capture_default_str();
  command->add_option("--log", options->bench.logs, "Logs to run (default: intel aces)")
      ->check(CLI::IsMember({"intel", "aces"}));
  command->add_option("--starts", options->bench.starts, "Global starts per log and method")
      ->check(CLI::Range(1, 100000));
  command->add_option("--follow", options->bench.follow_scans,
                      "Scans the session must stay correct after the fix");
  command->add_option("--max-acquisition", options->bench.max_acquisition_scans,
                      "Scans without a verified pose before a start counts as no fix");
  command->add_option("--quick-scans", options->bench.quick_scans, "Scans in the --quick slice")
      ->check(CLI::Range(50, 100000));
  command->add_option("--method", options->bench.methods, "Methods to run (default: all)")
      ->check(CLI::IsMember({"PSO-ALM", "MCL", "hybrid"}));
  command
      ->add_option("--config", options->config_path,
                   "Config YAML applied on top of every method's configuration")
      ->check(CLI::ExistingFile);
  command->add_flag(
      "--ablation", options->bench.ablation,
      "Also run PSO-ALM with parts of the scaled global search and of the tracker removed");
  command
      ->add_option("--ablation-starts", options->bench.ablation_starts,
                   "Global starts per ablation row (default 25, quick 2)")
      ->check(CLI::Range(1, 100000));
  command->add_option("--jobs", options->bench.jobs, "Experiments run in parallel")
      ->check(CLI::Range(1, 64));
  command->add_flag("--no-tracking", options->no_tracking, "Skip the tracking runs");
  command->add_flag("--no-global", options->no_global, "Skip the global-localization runs");
  command->add_option("--seed", options->bench.seed, "Master seed (same seed, same numbers)")
      ->check(whole_number_of<uint64_t>());
  command->add_flag("--quiet", options->quiet, "No progress output");
  command->callback([options] { run_bench_real(*options); });
}

}  // namespace psoloc
