#pragma once

// run_log: feeds a CARMEN log through any Localizer, scan by scan, and collects
// the per-scan outcomes. `psoloc localize` offline (in-process core) and with --server
// (RemoteLocalizer over gRPC) share this one code path.

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <optional>
#include <vector>

#include "core/common/result.h"
#include "core/io/carmen_log.h"
#include "core/localize/localizer.h"

namespace psoloc {

struct ScanOutcome {
  size_t scan_index = 0;
  double timestamp_s = 0.0;
  std::optional<Pose2> true_pose;
  LocalizationResult result;
  // True when this scan's pose came later, as the verified anchor of an
  // Algorithm 4 pair (its own result was NEED_MORE_DATA at the time).
  bool pose_from_anchor = false;
};

struct LogRun {
  std::vector<ScanOutcome> outcomes;
  double wall_ms = 0.0;
  size_t log_scans = 0;      // scans in the log; more than outcomes when interrupted
  bool interrupted = false;  // RunOptions::stop was set before the log's end
};

struct RunOptions {
  // Called after each scan (done, total) for progress display; may be empty.
  std::function<void(size_t, size_t)> on_progress;
  // Called with each scan's outcome as its estimate arrives, and once more for the
  // first scan of an Algorithm 4 pair when a later estimate verifies it (then with
  // pose_from_anchor set), just before that later scan's own call. May be empty.
  std::function<void(const ScanOutcome&)> on_outcome;
  // When set (by a SIGINT handler, say) the run ends after the scan in progress and
  // returns what it has, interrupted = true. Read between scans and while pacing.
  const std::atomic<bool>* stop = nullptr;
  // Replay pacing: 0 = as fast as possible; 1.0 = the log's own rate, 2.0 = twice as fast.
  double rate = 0.0;
};

// Runs every scan of the log in order. The odometry delta given with scan i is
// odom[i-1]^-1 * odom[i] from the log.
LogRun run_log(Localizer& localizer, const CarmenLog& log, const RunOptions& options = {});

struct RunOutputs {
  std::optional<std::filesystem::path> tum_path;  // --out
  // --report; its hypotheses go beside it (hypotheses_csv_path, core/io/hypotheses_csv.h).
  std::optional<std::filesystem::path> report_path;
  bool include_unverified = false;  // --all
};

// Writes the TUM trajectory, the CSV report of a run and, with the report, its
// hypotheses CSV (see the README for columns).
Status write_run_outputs(const LogRun& run, const RunOutputs& outputs);

// The --per-scan table: its header, and one line per outcome (scan, time, status,
// hypotheses, pose, fitness, repeats and, with truth, the errors; "anchor" marks a
// pair's first scan verified later).
void print_scan_header(std::FILE* out);
void print_scan_line(const ScanOutcome& outcome, std::FILE* out);

// Prints the human summary: counts per status, timing, and where the log has
// truth, mean/max errors, traps (> 15 cm or > 15 deg) and Q_e (Eq. 6).
// With per_scan, the per-scan table first (for callers that did not stream it).
void print_run_summary(const LogRun& run, std::FILE* out, bool per_scan = false);

}  // namespace psoloc
