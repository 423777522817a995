#pragma once

// `psoloc-lab bench paper`: the paper's experiments (section 3, Tables 2-5, Figs. 6-12)
// on the bundled workspace with Pepper's layout, psoloc's numbers side by side with
// the paper's. Writes DIR/report.md, one CSV per table and the SVG figures.

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "tools/lab/paper/paper_reference.h"

namespace psoloc {

struct PaperBenchOptions {
  bool quick = false;  // few seeds and a subset of every sweep (seconds, for CI)
  int seeds = 0;       // trials per row; 0 = 2 with quick, else 10
  uint64_t seed = 1;   // master seed: the same seed gives the same numbers (timings aside)
  std::filesystem::path out_dir = "bench-paper";
  std::filesystem::path reference_path = default_reference_path();
  // Which columns to run, in order: "paper" (paper_preset()) and/or "default".
  std::vector<std::string> presets = {"paper", "default"};
  std::FILE* progress = stdout;  // null = silent
};

struct PaperBenchSummary {
  std::filesystem::path report_path;
  std::vector<std::filesystem::path> files;  // everything written (CSV, SVG, report)
  double wall_s = 0.0;
  double cpu_s = 0.0;
  int seeds = 0;       // trials per row, as run
  bool quick = false;  // a --quick run: indicative only
};

// Fails, naming the cause, on a bad preset name, an unreadable reference file or an
// output directory that cannot be written.
Result<PaperBenchSummary> run_paper_bench(const PaperBenchOptions& options);

}  // namespace psoloc
