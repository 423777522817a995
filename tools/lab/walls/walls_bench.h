#pragma once

// `psoloc-lab bench walls` (issue 10 item 6): for each public log with a reference,
// `map build` and `map build --walls` on its GMapping-corrected log, then the raw log
// localized against each with the default configuration (no preset), scored on the
// scans that have a reference pose. Writes DIR/walls.md (docs/results/walls/).

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/mapping/wall_map_fitness.h"

namespace psoloc {

struct WallsBenchOptions {
  std::filesystem::path data_dir = "../shared/data";
  std::filesystem::path out_dir = "bench-walls";
  std::vector<std::string> logs;  // empty: intel aces mit-csail fr079
  size_t max_scans = 0;           // raw scans per log (0 = all)
  std::string command_line;       // for the report's header
  std::FILE* progress = stdout;   // null = silent
};

// One log localized against one map.
struct WallsRun {
  std::string log;
  std::string map_kind;       // "grid" or "walls"
  size_t scans = 0;           // raw scans fed
  size_t verified = 0;        // LOCALIZED with a pose
  size_t judged = 0;          // verified scans with a reference pose
  size_t wrong = 0;           // judged and > 0.5 m or > 10 deg off
  double mean_error_m = 0.0;  // over judged
  double max_error_m = 0.0;
  double max_error_rad = 0.0;
  double cpu_ms_per_scan = 0.0;
};

struct WallsLogResult {
  std::string log;
  size_t wall_count = 0;
  WallMapFitness fitness;
  WallsRun grid;
  WallsRun walls;
};

struct WallsBenchSummary {
  std::filesystem::path report_path;
  std::vector<WallsLogResult> logs;
  // Every log: the fitness check calls the wall map fit exactly when it localizes
  // (0 wrong verified, mean error <= 2x the grid's).
  bool target_met = false;
};

Result<WallsBenchSummary> run_walls_bench(const WallsBenchOptions& options);

}  // namespace psoloc
