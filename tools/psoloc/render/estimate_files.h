#pragma once

// Reading an estimate back for rendering: from a TUM trajectory (`psoloc localize
// --out`) by timestamp, or from a run report CSV (`--report`) by scan index.

#include <cstddef>
#include <filesystem>
#include <optional>

#include "core/common/result.h"
#include "core/geometry/pose2.h"

namespace psoloc {

// The pose whose timestamp is nearest `timestamp_s` within tolerance_s; nullopt when
// none is. Errors name the file and line.
Result<std::optional<Pose2>> find_tum_pose(const std::filesystem::path& path, double timestamp_s,
                                           double tolerance_s = 1e-3);

// The row with scan == scan_index and has_pose == 1; nullopt when there is none.
Result<std::optional<Pose2>> find_report_pose(const std::filesystem::path& path, size_t scan_index);

}  // namespace psoloc
