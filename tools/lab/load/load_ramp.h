#pragma once

// The session counts `psoloc-lab bench load --ramp` tries, and its knee: the largest
// count that was sustained before the first one that was not (issue 6).

#include <cstddef>
#include <optional>
#include <vector>

#include "tools/lab/load/load_run.h"

namespace psoloc {

// 10, 20, 40, 60, 80, 100, 120, ... (+20) up to and including `max_sessions`
// (which is appended when it is not on the list). Empty for 0.
std::vector<size_t> ramp_session_counts(size_t max_sessions);

struct RampKnee {
  std::optional<size_t> sustained_sessions;  // the knee; none if even the first step failed
  std::optional<size_t> first_failed;        // the first step that was not sustained
};

// Walks the steps in order and stops at the first one that is not sustained.
RampKnee find_knee(const std::vector<LoadReport>& steps, double p99_limit_ms);

}  // namespace psoloc
