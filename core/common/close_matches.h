#pragma once

// close_matches: the known names nearest to a mistyped one, for "unknown key"
// errors that suggest what was meant (`populaton` -> `pso.population`).

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace psoloc {

// Levenshtein distance (insert, delete, substitute each cost 1). O(|a| |b|).
size_t edit_distance(std::string_view a, std::string_view b);

// Up to `max_results` candidates, nearest first (ties in the given order), whose
// distance to `name` is at most a third of the longer one's length (at least 1).
// Dotted keys are also compared by their last part, so `population` finds
// `pso.population` and `pso.populaton` finds it too.
std::vector<std::string> close_matches(std::string_view name,
                                       const std::vector<std::string>& candidates,
                                       size_t max_results = 3);

// "; did you mean a, b or c?" or "" when there is none: the tail of an error line.
std::string did_you_mean(const std::vector<std::string>& matches);

}  // namespace psoloc
