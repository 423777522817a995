#pragma once

// `psoloc-lab bench integrity` (issue 10, item 8): is a verified pose ever wrong,
// with the configuration a user gets without flags (or, for a before/after, a
// named preset: `--preset room` is the former default)?
//  - Simulation: every world of core/sim/worlds x sensor (Pepper's three lasers,
//    one 270 deg laser) x range noise (+-1 %, +-5 %, Eq. 5) x seeds.
//  - Real logs (../shared/data, Intel and ACES): global starts evenly spaced along
//    each raw log, the log cut at each start, judged against the reference poses
//    (tools/lab/real) where the reference can be trusted.
// Writes DIR/report.md (the table first), CSVs and one SVG per world of the
// hypotheses over time.

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "core/common/result.h"

namespace psoloc {

struct IntegrityBenchOptions {
  bool quick = false;  // few seeds, starts and scans: indicative only (CI)
  std::filesystem::path data_dir = "../shared/data";
  std::filesystem::path out_dir = "bench-integrity";
  int seeds = 0;                    // per simulation row; 0 = 20 (quick: 2)
  std::vector<std::string> worlds;  // empty: every world
  bool real = true;                 // run the real logs (skipped with a note when absent)
  std::vector<std::string> logs;    // empty: intel and aces
  int real_starts = 0;              // per log; 0 = 20 (quick: 2)
  size_t real_scans = 0;            // scans fed from each start; 0 = 150 (quick: 100: the
                                    // default needs tens of scans to a fix on Intel)
  uint64_t seed = 1;                // master seed: simulation and localizer seeds
  std::string preset = "default";   // `psoloc localize --preset`: what is measured
  int jobs = 1;                     // runs in parallel (results do not depend on it)
  std::string command_line;         // written at the top of the report
  std::FILE* progress = stderr;     // null = silent; a bar only on a terminal
};

struct IntegrityBenchSummary {
  std::filesystem::path report_path;  // DIR/report.md
  double wall_s = 0.0;
  size_t sim_verified = 0;
  size_t sim_wrong = 0;
  size_t real_verified = 0;
  size_t real_wrong = 0;
};

Result<IntegrityBenchSummary> run_integrity_bench(const IntegrityBenchOptions& options);

}  // namespace psoloc
