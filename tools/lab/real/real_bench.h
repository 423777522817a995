#pragma once

// `psoloc-lab bench real`: builds the maps from the GMapping-corrected logs, runs
// tracking (PSO-ALM and MCL) and the global-localization experiment (PSO-ALM, MCL,
// hybrid) on Intel and ACES, and writes DIR/real.md with its CSV tables and SVG
// figures under DIR/real/ (docs/results/real.md is this report).

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "core/common/result.h"

namespace psoloc {

struct RealBenchOptions {
  bool quick = false;  // the first quick_scans scans of Intel, few starts (CI, < 1 min)
  std::filesystem::path data_dir = "../shared/data";
  std::filesystem::path out_dir = "bench-real";
  std::vector<std::string> logs;     // empty: intel and aces (quick: intel)
  int starts = 0;                    // global starts per log and method; 0 = 50 (quick: 3)
  size_t follow_scans = 0;           // 0 = 200 (quick: 40)
  size_t max_acquisition_scans = 0;  // 0 = 300 (quick: 120)
  size_t quick_scans = 700;
  bool tracking = true;
  bool global = true;
  // What scaling the search buys: PSO-ALM global runs on the last log with the
  // search cut down (Table 1's swarm, no PSO, one hypothesis) next to the preset.
  bool ablation = false;
  int ablation_starts = 0;  // 0 = 25 (quick: 2)
  uint64_t seed = 1;
  int jobs = 1;  // experiments run on this many threads (results do not depend on it)
  // Methods to run, by name: "PSO-ALM", "MCL", "hybrid" (empty = all; tracking runs
  // PSO-ALM and MCL only).
  std::vector<std::string> methods;
  std::string config_yaml;       // applied on top of every method's config (see real_method_config)
  std::FILE* progress = stdout;  // null = silent
};

struct RealBenchSummary {
  std::filesystem::path report_path;  // DIR/real.md
  std::vector<std::filesystem::path> files;
  double wall_s = 0.0;
};

Result<RealBenchSummary> run_real_bench(const RealBenchOptions& options);

}  // namespace psoloc
