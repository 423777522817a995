#include "server/session/latency_histogram.h"

#include <algorithm>
#include <cmath>

namespace psoloc {

void LatencyHistogram::add(double latency_ms) {
  int bin = 0;
  if (latency_ms > kFirstEdgeMs) {
    bin = static_cast<int>(std::ceil(std::log(latency_ms / kFirstEdgeMs) / std::log(kGrowth)));
  }
  bin = std::clamp(bin, 0, kBins - 1);
  ++bins_[static_cast<size_t>(bin)];
  ++count_;
}

double LatencyHistogram::quantile_ms(double q) const {
  if (count_ == 0) return 0.0;
  const auto rank =
      static_cast<uint64_t>(std::ceil(std::clamp(q, 0.0, 1.0) * static_cast<double>(count_)));
  uint64_t seen = 0;
  for (int bin = 0; bin < kBins; ++bin) {
    seen += bins_[static_cast<size_t>(bin)];
    if (seen >= std::max<uint64_t>(rank, 1)) return kFirstEdgeMs * std::pow(kGrowth, bin);
  }
  return kFirstEdgeMs * std::pow(kGrowth, kBins - 1);
}

}  // namespace psoloc
