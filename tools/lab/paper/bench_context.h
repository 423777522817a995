#pragma once

// What every experiment of `psoloc-lab bench paper` shares: the options, the paper's
// numbers, the configurations compared (one column each) and the seeds.

#include <cstdint>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "core/localize/localizer_config.h"
#include "core/sim/simulation.h"
#include "tools/lab/paper/paper_bench.h"
#include "tools/lab/paper/paper_reference.h"
#include "tools/lab/report/report_writer.h"

namespace psoloc {

struct BenchPreset {
  std::string name{};    // "paper" or "default" (file names)
  std::string label{};   // column prefix: "paper_preset" or "default_preset"
  std::string column{};  // report column header
  LocalizerConfig config;
};

// One row of the report's summary: a paper result, the paper's value, and per
// preset psoloc's value and the verdict in words (tools/lab/report/verdict.h).
struct SummaryRow {
  int order = 0;  // rows are listed by this (Tables 2-5, Q_e, lab, Fig. 12, obstacles)
  std::string result{};
  std::string paper{};
  std::vector<std::string> values{};    // one per preset
  std::vector<std::string> verdicts{};  // one per preset
};

struct BenchContext {
  PaperBenchOptions options;
  PaperReference reference;
  std::vector<BenchPreset> presets{};
  int seeds = 10;  // trials per row
  // Filled by the experiments as they run, read by the summary and by later
  // experiments (the obstacle table compares its baseline with the grid's cell).
  std::vector<SummaryRow> summary{};
  std::map<std::string, double> measured;  // "<preset label>.<key>" -> value

  // A reproducible seed for trial `trial` of experiment `experiment`, row `row`.
  uint64_t trial_seed(uint64_t experiment, uint64_t row, uint64_t trial) const;
  // The M1..M7 run of trial `trial` with pcL / pcc perturbation: its seed depends
  // on the condition only, so the same condition gets the same scans wherever it
  // appears (the grid's pcL 1 / pcc 1 cell, the obstacle table's obstacle-free
  // row, the headline accuracy table).
  SimulationConfig path_simulation(double pcl_percent, double pcc_percent, int trial) const;
  // The localizer seed that goes with a path simulation's seed.
  static uint64_t path_localizer_seed(const SimulationConfig& sim) { return sim.seed + 17; }
  // The paper's number for `key` (NaN when the reference file lacks it).
  double paper(const std::string& key) const;
  // "x (Table 2)" or "n/a".
  std::string paper_cell(const std::string& key, int decimals) const;
};

// Each experiment appends its section (text, tables, figures) to the report and
// its rows to context.summary.
void run_headline_accuracy(BenchContext& context, ReportWriter& report);     // the README's table
void run_simulation_grid(BenchContext& context, ReportWriter& report);       // Figs. 6-10
void run_population_sweep(BenchContext& context, ReportWriter& report);      // Table 2
void run_fov_sweep(BenchContext& context, ReportWriter& report);             // Table 3
void run_odometry_comparison(BenchContext& context, ReportWriter& report);   // Table 4
void run_optimizer_comparison(BenchContext& context, ReportWriter& report);  // Table 5
void run_obstacles(BenchContext& context, ReportWriter& report);             // section 3.3.5
void run_convergence(BenchContext& context, ReportWriter& report);           // Fig. 12

// The summary rows as one table (ordered by SummaryRow::order).
ReportTable summary_table(const BenchContext& context);

}  // namespace psoloc
