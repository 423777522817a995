#pragma once

// LatencyHistogram: end-to-end latencies of one session (scan received -> estimate
// ready) in log-spaced bins, for the p50/p99 of the summary logged at close. Fixed
// memory (1.5 KiB) however long the session runs, where keeping every sample
// would grow by 8 bytes a scan; a percentile is exact to one bin, 5 % of its value.

#include <array>
#include <cstdint>

namespace psoloc {

class LatencyHistogram {
 public:
  void add(double latency_ms);
  uint64_t count() const { return count_; }
  // The q-quantile (0 < q <= 1), ms, as the upper edge of its bin; 0 when empty.
  double quantile_ms(double q) const;

 private:
  // Bins grow by 5 % from 1 us: 380 of them reach past 100 s; beyond goes in the last.
  static constexpr double kFirstEdgeMs = 0.001;
  static constexpr double kGrowth = 1.05;
  static constexpr int kBins = 380;
  std::array<uint32_t, kBins> bins_{};
  uint64_t count_ = 0;
};

}  // namespace psoloc
