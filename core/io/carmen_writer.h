#pragma once

// Writer for CARMEN text logs, the inverse of read_carmen_log: per scan an ODOM
// line, one laser line per laser (same timestamp), then TRUEPOS when the scan has a
// true pose. Ranges are written with %.4f, poses and timestamps with %.6f, beam
// angles with %.9f, so that write -> read round-trips to those precisions.

#include <filesystem>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/io/carmen_log.h"

namespace psoloc {

enum class CarmenLaserRecord {
  kRobotLaser1,  // any laser layout; the mount is stored as laser pose vs robot pose
  kFlaser,       // only one laser per scan, at -90 deg with the FLASER increment and identity mount
};

struct CarmenWriteOptions {
  CarmenLaserRecord laser_record = CarmenLaserRecord::kRobotLaser1;
  std::string hostname = "psoloc";    // the ipc_hostname field
  std::vector<std::string> comments;  // written first, one `# ` line each
  bool write_odom = true;             // an ODOM line before each scan
};

// The log as CARMEN text. Fails (naming the scan and field) when a scan cannot be
// represented, e.g. two lasers with kFlaser, or a non-finite pose.
Result<std::string> format_carmen_log(const CarmenLog& log, const CarmenWriteOptions& options = {});

// The log as read_carmen_log reads back the file write_carmen_log writes (the
// precisions above): what `psoloc localize` gets from `psoloc simulate`.
Result<CarmenLog> carmen_round_trip(const CarmenLog& log);

// Writes format_carmen_log(log) to `path` (plain text; no compression).
Status write_carmen_log(const CarmenLog& log, const std::filesystem::path& path,
                        const CarmenWriteOptions& options = {});

}  // namespace psoloc
