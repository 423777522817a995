#include "tools/lab/load/latency_stats.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "core/common/sample_stats.h"

namespace psoloc {

double percentile_sorted(const std::vector<double>& sorted_ms, double q) {
  if (sorted_ms.empty()) return 0.0;
  return nearest_rank_quantile_sorted(sorted_ms, q / 100.0);
}

LatencySummary summarize_latencies(std::vector<double> samples_ms) {
  LatencySummary summary;
  if (samples_ms.empty()) return summary;
  std::sort(samples_ms.begin(), samples_ms.end());
  summary.count = samples_ms.size();
  summary.p50_ms = percentile_sorted(samples_ms, 50.0);
  summary.p90_ms = percentile_sorted(samples_ms, 90.0);
  summary.p99_ms = percentile_sorted(samples_ms, 99.0);
  summary.max_ms = samples_ms.back();
  summary.mean_ms = std::accumulate(samples_ms.begin(), samples_ms.end(), 0.0) /
                    static_cast<double>(samples_ms.size());
  return summary;
}

std::string to_string(const LatencySummary& summary) {
  char text[160];
  std::snprintf(text, sizeof(text), "p50 %.3f ms, p90 %.3f ms, p99 %.3f ms, max %.3f ms (n = %zu)",
                summary.p50_ms, summary.p90_ms, summary.p99_ms, summary.max_ms, summary.count);
  return text;
}

}  // namespace psoloc
