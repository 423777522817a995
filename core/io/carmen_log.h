#pragma once

// Reader for CARMEN text logs, the public datasets' format. Reads ODOM, FLASER,
// ROBOTLASER1 and TRUEPOS records; skips `#` comments and every other record
// (PARAM, NEFF, ...). `.gz` and `.xz` files are decompressed transparently.

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/result.h"
#include "core/geometry/pose2.h"
#include "core/scan/scan.h"

namespace psoloc {

struct LogScan {
  size_t index = 0;                // 0-based scan index in the log
  double timestamp_s = 0.0;        // the record's ipc timestamp
  Scan scan;                       // scan.timestamp_s == timestamp_s
  Pose2 odometry;                  // robot odometry pose at scan time (odometry frame)
  std::optional<Pose2> true_pose;  // from TRUEPOS, when the log has it
  size_t line = 0;                 // 1-based line of the (first) laser record
};

struct CarmenLog {
  std::vector<LogScan> scans;
  size_t odometry_records = 0;  // ODOM lines read
};

struct CarmenReadOptions {
  // FLASER lines carry no range limits. A reading at or beyond this is no return.
  // 0 = use the largest reading in the log's FLASER records (the dataset's
  // no-return value, e.g. 81.83 for Intel, 50.00 for ACES).
  double flaser_range_max_m = 0.0;
  double flaser_range_min_m = 0.0;
  // Stop after this many scans (0 = all), for quick runs on long logs.
  size_t max_scans = 0;
};

// Reads a whole log. A malformed line fails with "<file>:<line>: <record> field
// <name>: <problem>", e.g. "intel.clf:12: FLASER field r_37: 'abc' is not a number".
Result<CarmenLog> read_carmen_log(const std::filesystem::path& path,
                                  const CarmenReadOptions& options = {});

// Parses log text already in memory (for tests and fuzzing); `name` is used in errors.
Result<CarmenLog> parse_carmen_log(std::string_view text, const std::string& name,
                                   const CarmenReadOptions& options = {});

// The motion between consecutive scans: deltas[i] = odom[i-1]^-1 * odom[i], in the
// robot frame at scan i-1 (deltas[0] is the identity).
std::vector<Pose2> odometry_deltas(const CarmenLog& log);

}  // namespace psoloc
