#pragma once

// Percentiles of latency samples for the network benchmarks (bench latency, load,
// soak). Nearest-rank percentiles: the reported value is always one that was
// measured, never an interpolation between two.

#include <cstddef>
#include <string>
#include <vector>

namespace psoloc {

struct LatencySummary {
  size_t count = 0;
  double p50_ms = 0.0;
  double p90_ms = 0.0;
  double p99_ms = 0.0;
  double max_ms = 0.0;
  double mean_ms = 0.0;
};

// Nearest-rank percentile of `sorted_ms` (ascending): the smallest sample with at
// least q percent of the samples at or below it. q in [0, 100]; 0 for no samples.
// O(1).
double percentile_sorted(const std::vector<double>& sorted_ms, double q);

// Sorts a copy and takes p50/p90/p99/max/mean. All zero for no samples. O(n log n).
LatencySummary summarize_latencies(std::vector<double> samples_ms);

// "p50 1.23 ms, p90 ..., p99 ..., max ... (n = 42)".
std::string to_string(const LatencySummary& summary);

}  // namespace psoloc
