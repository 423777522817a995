#include "core/common/sample_stats.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

namespace psoloc {
namespace {

// Rank ceil(q * n), 1-based, as a 0-based index; rank 0 (q = 0) is the minimum.
size_t nearest_rank_index(size_t n, double q) {
  const double clamped = std::clamp(q, 0.0, 1.0);
  const auto rank = static_cast<size_t>(std::ceil(clamped * static_cast<double>(n)));
  return rank == 0 ? 0 : std::min(rank, n) - 1;
}

}  // namespace

double nearest_rank_quantile_sorted(std::span<const double> sorted, double q) {
  if (sorted.empty()) return std::numeric_limits<double>::quiet_NaN();
  return sorted[nearest_rank_index(sorted.size(), q)];
}

double nearest_rank_quantile(std::vector<double> values, double q) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  const auto k = static_cast<std::ptrdiff_t>(nearest_rank_index(values.size(), q));
  std::nth_element(values.begin(), values.begin() + k, values.end());
  return values[static_cast<size_t>(k)];
}

double median(std::vector<double> values) {
  std::erase_if(values, [](double v) { return !std::isfinite(v); });
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(values.begin(), values.end());
  const size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

}  // namespace psoloc
