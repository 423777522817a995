#include "core/common/close_matches.h"

#include <algorithm>
#include <cstdint>
#include <numeric>

namespace psoloc {
namespace {

std::string_view last_part(std::string_view key) {
  const size_t dot = key.rfind('.');
  return dot == std::string_view::npos ? key : key.substr(dot + 1);
}

// A third of the longer name: one typo in a short key, a few in a long one, and never
// an unrelated key of similar length.
size_t allowed_distance(std::string_view a, std::string_view b) {
  return std::max<size_t>(1, std::max(a.size(), b.size()) / 3);
}

}  // namespace

size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<size_t> row(b.size() + 1);
  std::iota(row.begin(), row.end(), size_t{0});
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::vector<std::string> close_matches(std::string_view name,
                                       const std::vector<std::string>& candidates,
                                       size_t max_results) {
  struct Scored {
    size_t distance;
    size_t order;
  };
  std::vector<Scored> scored;
  for (size_t i = 0; i < candidates.size(); ++i) {
    const std::string& candidate = candidates[i];
    size_t best = SIZE_MAX;
    if (const size_t d = edit_distance(name, candidate); d <= allowed_distance(name, candidate)) {
      best = d;
    }
    const std::string_view tail = last_part(candidate);
    const std::string_view name_tail = last_part(name);
    if (tail != candidate || name_tail != name) {
      if (const size_t d = edit_distance(name_tail, tail); d <= allowed_distance(name_tail, tail)) {
        best = std::min(best, d);
      }
    }
    if (best != SIZE_MAX) scored.push_back({best, i});
  }
  std::stable_sort(scored.begin(), scored.end(),
                   [](const Scored& a, const Scored& b) { return a.distance < b.distance; });
  std::vector<std::string> out;
  for (size_t i = 0; i < scored.size() && out.size() < max_results; ++i) {
    out.push_back(candidates[scored[i].order]);
  }
  return out;
}

std::string did_you_mean(const std::vector<std::string>& matches) {
  if (matches.empty()) return "";
  std::string text = "; did you mean ";
  for (size_t i = 0; i < matches.size(); ++i) {
    if (i > 0) text += i + 1 == matches.size() ? " or " : ", ";
    text += matches[i];
  }
  return text + "?";
}

}  // namespace psoloc
