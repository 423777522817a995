// `psoloc-lab bench integrity`: wrong verified poses, coverage, AMBIGUOUS share and
// NEES with the default configuration (integrity/integrity_bench.h); writes
// DIR/report.md with its CSVs and one SVG per world.

#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>

#include "tools/lab/commands/bench_group.h"
#include "tools/lab/integrity/integrity_bench.h"
#include "tools/psoloc/run/command_error.h"

namespace psoloc {

namespace {

struct BenchIntegrityOptions {
  IntegrityBenchOptions bench;
  std::string data_dir = "../shared/data";
  std::string out_dir = "bench-integrity";
  bool quiet = false;
  bool no_real = false;
  bool no_whole_logs = false;
  bool no_sim = false;
};

std::string command_line(const BenchIntegrityOptions& o) {
  std::string line = "psoloc-lab bench integrity";
  if (o.bench.quick) line += " --quick";
  line += " --out " + o.out_dir + " --data " + o.data_dir;
  if (o.bench.seeds > 0) line += " --seeds " + std::to_string(o.bench.seeds);
  for (const std::string& w : o.bench.worlds) line += " --world " + w;
  if (o.bench.random_paths) line += " --random-paths";
  if (o.no_sim) line += " --no-sim";
  if (o.no_real) line += " --no-real";
  for (const std::string& l : o.bench.logs) line += " --log " + l;
  if (o.bench.real_starts > 0) line += " --starts " + std::to_string(o.bench.real_starts);
  if (o.bench.real_scans > 0) line += " --scans " + std::to_string(o.bench.real_scans);
  if (o.bench.windows != 0) line += " --windows " + std::to_string(o.bench.windows);
  if (o.bench.window_scans > 0) line += " --window-scans " + std::to_string(o.bench.window_scans);
  if (o.no_whole_logs) line += " --no-whole-logs";
  if (o.bench.preset != "default") line += " --preset " + o.bench.preset;
  if (o.bench.odometry_error) line += " --odom-error";
  line += " --seed " + std::to_string(o.bench.seed) + " --jobs " + std::to_string(o.bench.jobs);
  return line;
}

void run_bench_integrity(BenchIntegrityOptions& options) {
  options.bench.data_dir = options.data_dir;
  options.bench.out_dir = options.out_dir;
  options.bench.progress = options.quiet ? nullptr : stderr;
  options.bench.real = !options.no_real;
  options.bench.whole_logs = !options.no_whole_logs;
  options.bench.simulation = !options.no_sim;
  options.bench.command_line = command_line(options);
  Result<IntegrityBenchSummary> summary = run_integrity_bench(options.bench);
  if (!summary.ok()) throw CommandError(summary.error());
  std::printf(
      "wrote %s in %.1f s wall: simulation %zu verified, %zu wrong; real logs %zu verified, "
      "%zu wrong; windows %zu of %zu right, %zu wrong verified\n",
      summary->report_path.c_str(), summary->wall_s, summary->sim_verified, summary->sim_wrong,
      summary->real_verified, summary->real_wrong, summary->windows_right, summary->windows,
      summary->window_wrong);
}

}  // namespace

void add_bench_integrity_subcommand(CLI::App& bench) {
  auto options = std::make_shared<BenchIntegrityOptions>();
  CLI::App* command = bench.add_subcommand(
      "integrity",
      "Wrong verified poses, coverage, AMBIGUOUS share and NEES with the default configuration "
      "(every world x sensor x noise, and global starts on the real logs)");
  command->add_flag("--quick", options->bench.quick,
                    "2 seeds, 2 starts of 100 scans per log: indicative only (CI)");
  command->add_option("--data", options->data_dir, "The shared data directory")
      ->capture_default_str();
  command->add_option("--out", options->out_dir, "Output directory (report.md, CSV, SVG)")
      ->capture_default_str();
  command->add_option("--seeds", options->bench.seeds, "Seeds per simulation row (default 20)")
      ->check(CLI::Range(1, 100000));
  command->add_option("--world", options->bench.worlds, "Worlds to run (default: all)");
  command->add_flag("--random-paths", options->bench.random_paths,
                    "Each simulated run drives the random path of its own run seed "
                    "(psoloc simulate --random-path SEED) instead of the world's hand path");
  command->add_flag("--no-sim", options->no_sim, "Skip the simulated worlds");
  command->add_flag("--no-real", options->no_real, "Skip the real logs");
  command
      ->add_option("--log", options->bench.logs,
                   "Real logs to run (default: intel aces fr079 mit-csail)")
      ->check(CLI::IsMember({"intel", "aces", "fr079", "mit-csail"}));
  command->add_option("--starts", options->bench.real_starts, "Global starts per log (default 20)")
      ->check(CLI::Range(1, 100000));
  command
      ->add_option("--scans", options->bench.real_scans,
                   "Scans fed from each start of a real log (default 150)")
      ->check(CLI::Range(10, 1000000));
  command
      ->add_option("--windows", options->bench.windows,
                   "Global-start windows per log (default 10; 0 = default, -1 = none)")
      ->check(CLI::Range(-1, 100000));
  command
      ->add_option("--window-scans", options->bench.window_scans,
                   "Scans per global-start window (default 1000)")
      ->check(CLI::Range(10, 1000000));
  command->add_flag("--no-whole-logs", options->no_whole_logs,
                    "Skip running each whole log from scan 0");
  command->add_option("--seed", options->bench.seed, "Master seed (same seed, same numbers)");
  command
      ->add_option("--preset", options->bench.preset,
                   "Configuration measured (default: what psoloc runs without flags)")
      ->check(CLI::IsMember({"default", "paper", "room", "building"}))
      ->capture_default_str();
  command->add_flag("--odom-error", options->bench.odometry_error,
                    "Simulated odometry with wheel slip and drift (psoloc simulate --odom-slip "
                    "--odom-drift) instead of exact odometry");
  command->add_option("--jobs", options->bench.jobs, "Runs in parallel")->check(CLI::Range(1, 64));
  command->add_flag("--quiet", options->quiet, "No progress bar");
  command->callback([options] { run_bench_integrity(*options); });
}

}  // namespace psoloc
