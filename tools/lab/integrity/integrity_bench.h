#pragma once

// `psoloc-lab bench integrity` (issue 10, item 8): is a verified pose ever wrong,
// with the configuration a user gets without flags (or, for a before/after, a
// named preset: `--preset room` is the former default)?
//  - Simulation: every world of core/sim/worlds x sensor (Pepper's three lasers,
//    one 270 deg laser) x range noise (+-1 %, +-5 %, Eq. 5) x seeds.
//  - Real logs (../shared/data: Intel, ACES, fr079): global starts evenly spaced
//    along each raw log, the log cut at each start, judged against the reference
//    poses (tools/lab/real) where the reference can be trusted: many short starts
//    (the rows of the main table), and few long windows (their own table: does a
//    window localize and stay right, how soon, how much of it is covered).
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
  bool simulation = true;           // run the worlds at all
  bool random_paths = false;      // each run drives the random path of its seed, not the hand path
  bool real = true;               // run the real logs (skipped with a note when absent)
  std::vector<std::string> logs;  // empty: intel, aces and fr079
  int real_starts = 0;            // per log; 0 = 20 (quick: 2)
  size_t real_scans = 0;          // scans fed from each start; 0 = 150 (quick: 100: the
                                  // default needs tens of scans to a fix on Intel)
  // Global-start windows (issue 10's targets): the raw log cut at evenly spaced
  // starts, window_scans scans each, the first start at scan 0 and the last ending
  // at the log's end.
  int windows = 0;                 // per log; 0 = 10 (quick: 1); -1 = none
  size_t window_scans = 0;         // 0 = 1000 (quick: 200)
  bool whole_logs = true;          // also each whole log from scan 0 (not with --quick)
  uint64_t seed = 1;               // master seed: simulation and localizer seeds
  std::string preset = "default";  // `psoloc localize --preset`: what is measured
  // Simulated odometry with wheel slip and drift (core/sim/odometry_noise.h, what
  // `psoloc simulate --odom-slip --odom-drift` writes) instead of exact odometry.
  bool odometry_error = false;
  int jobs = 1;                  // runs in parallel (results do not depend on it)
  std::string command_line;      // written at the top of the report
  std::FILE* progress = stderr;  // null = silent; a bar only on a terminal
};

struct IntegrityBenchSummary {
  std::filesystem::path report_path;  // DIR/report.md
  double wall_s = 0.0;
  size_t sim_verified = 0;
  size_t sim_wrong = 0;
  size_t real_verified = 0;
  size_t real_wrong = 0;
  size_t windows = 0;        // global-start windows run
  size_t windows_right = 0;  // of those, localized with 0 wrong verified poses
  size_t window_wrong = 0;   // wrong verified poses over all windows
};

Result<IntegrityBenchSummary> run_integrity_bench(const IntegrityBenchOptions& options);

}  // namespace psoloc
