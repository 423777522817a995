#pragma once

// What every experiment of `psoloc-lab bench paper` shares: the options, the paper's
// numbers, the configurations compared (one column each) and the seeds.

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "core/localize/localizer_config.h"
#include "tools/lab/paper/paper_bench.h"
#include "tools/lab/paper/paper_reference.h"
#include "tools/lab/report/report_writer.h"

namespace psoloc {

struct BenchPreset {
  std::string name;    // "paper" or "default" (file names)
  std::string label;   // column prefix: "paper_preset" or "default_preset"
  std::string column;  // report column header
  LocalizerConfig config;
};

struct BenchContext {
  PaperBenchOptions options;
  PaperReference reference;
  std::vector<BenchPreset> presets;
  int seeds = 10;  // trials per row

  // A reproducible seed for trial `trial` of experiment `experiment`, row `row`.
  uint64_t trial_seed(uint64_t experiment, uint64_t row, uint64_t trial) const;
  // The paper's number for `key` (NaN when the reference file lacks it).
  double paper(const std::string& key) const;
  // "x (Table 2)" or "n/a".
  std::string paper_cell(const std::string& key, int decimals) const;
};

// Each experiment appends its section (text, tables, figures) to the report.
void run_simulation_grid(const BenchContext& context, ReportWriter& report);       // Figs. 6-10
void run_population_sweep(const BenchContext& context, ReportWriter& report);      // Table 2
void run_fov_sweep(const BenchContext& context, ReportWriter& report);             // Table 3
void run_odometry_comparison(const BenchContext& context, ReportWriter& report);   // Table 4
void run_optimizer_comparison(const BenchContext& context, ReportWriter& report);  // Table 5
void run_obstacles(const BenchContext& context, ReportWriter& report);             // section 3.3.5
void run_convergence(const BenchContext& context, ReportWriter& report);           // Fig. 12

}  // namespace psoloc
