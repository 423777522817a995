#pragma once

// Map names double as file names in --data-dir, so they are restricted:
// 1-128 characters of [A-Za-z0-9._-], and not "." or "..". That excludes path
// separators, so no name can escape the data directory ("../x", "/abs").

#include <string>

#include "core/common/result.h"

namespace psoloc {

inline constexpr size_t kMaxMapNameLength = 128;

// The message names the problem, e.g. "map name '../x' has '/' at position 2;
// allowed are A-Z a-z 0-9 . _ -".
Status validate_map_name(const std::string& name);

}  // namespace psoloc
