// `psoloc-lab bench paper`: runs the paper's experiments (bench/paper_bench.h) and
// writes the side-by-side report.

#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>

#include "tools/lab/commands/bench_group.h"
#include "tools/lab/paper/paper_bench.h"
#include "tools/psoloc/run/command_error.h"
#include "tools/psoloc/run/number_option.h"

namespace psoloc {

namespace {

struct BenchPaperOptions {
  PaperBenchOptions bench;
  std::string out_dir = "bench-paper";
  std::string reference = default_reference_path().string();
  bool quiet = false;
};

void run_bench_paper(BenchPaperOptions& options) {
  options.bench.out_dir = options.out_dir;
  options.bench.reference_path = options.reference;
  options.bench.progress = options.quiet ? nullptr : stdout;
  Result<PaperBenchSummary> summary = run_paper_bench(options.bench);
  if (!summary.ok()) throw CommandError(summary.error());
  std::printf("wrote %s (%zu files) in %.1f s wall, %.1f s CPU\n", summary->report_path.c_str(),
              summary->files.size(), summary->wall_s, summary->cpu_s);
  if (summary->quick) {
    std::printf("INDICATIVE ONLY: --quick, %d seeds per row and a subset of every sweep\n",
                summary->seeds);
  }
}

}  // namespace

void add_bench_paper_subcommand(CLI::App& bench) {
  auto options = std::make_shared<BenchPaperOptions>();
  CLI::App* command = bench.add_subcommand(
      "paper", "Reproduce the paper's experiments (Tables 2-5, Figs. 6-12) side by side");
  command->add_flag("--quick", options->bench.quick,
                    "Few seeds and a subset of every sweep (seconds, for CI)");
  command
      ->add_option("--seeds", options->bench.seeds,
                   "Trials per row (default: 2 with --quick, else 10)")
      ->check(CLI::Range(1, 10000));
  command->add_option("--seed", options->bench.seed, "Master seed (same seed, same numbers)")
      ->check(whole_number_of<uint64_t>());
  command->add_option("--out", options->out_dir, "Output directory (report.md, CSV, SVG)");
  command
      ->add_option("--preset", options->bench.presets,
                   "Columns to run, in order: paper and/or default")
      ->check(CLI::IsMember({"paper", "default"}));
  command
      ->add_option("--reference", options->reference,
                   "The paper's numbers (docs/results/paper_reference.yaml)")
      ->check(CLI::ExistingFile);
  command->add_flag("--quiet", options->quiet, "No progress output");
  command->callback([options] { run_bench_paper(*options); });
}

}  // namespace psoloc
