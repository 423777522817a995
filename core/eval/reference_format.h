#pragma once

// Reference trajectories for `psoloc eval --reference`, in either format a user has:
// a TUM file (`t x y z qx qy qz qw`, what evo users and `psoloc simulate --truth-out`
// write) or the reference-pose table of the public logs
// (reference_poses/<name>.gfs_reference.txt, 9 columns). The format is told from
// the first record, so a TUM file is never read as the table (its columns would be
// taken as scan index, time, x, ...) and anything else is refused.

#include <filesystem>
#include <string>

#include "core/common/result.h"
#include "core/eval/trajectory_eval.h"

namespace psoloc {

enum class ReferenceFormat { kTum, kReferencePoses };

const char* to_string(ReferenceFormat format);

// The format of `text`'s first non-comment line; the error names the file, the
// line and both accepted layouts.
Result<ReferenceFormat> detect_reference_format(const std::string& text, const std::string& name);

struct ReferenceTrajectory {
  ReferenceFormat format = ReferenceFormat::kTum;
  Trajectory poses;
};

Result<ReferenceTrajectory> parse_reference_trajectory(const std::string& text,
                                                       const std::string& name);
Result<ReferenceTrajectory> read_reference_trajectory(const std::filesystem::path& path);

}  // namespace psoloc
