#include "server/session/latency_histogram.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

namespace psoloc {
namespace {

TEST(LatencyHistogram, EmptyIsZero) {
  LatencyHistogram h;
  EXPECT_EQ(h.count(), 0u);
  EXPECT_EQ(h.quantile_ms(0.5), 0.0);
}

// Against the exact quantiles of the same samples: within one bin (5 %).
TEST(LatencyHistogram, QuantilesWithinOneBinOfTheExactOnes) {
  std::mt19937 random(7);
  std::lognormal_distribution<double> latency(0.0, 1.0);  // median 1 ms, long tail
  LatencyHistogram h;
  std::vector<double> samples;
  for (int i = 0; i < 10000; ++i) {
    samples.push_back(latency(random));
    h.add(samples.back());
  }
  std::sort(samples.begin(), samples.end());
  for (const double q : {0.5, 0.9, 0.99}) {
    const double exact = samples[static_cast<size_t>(q * samples.size()) - 1];
    EXPECT_GE(h.quantile_ms(q), exact * 0.999) << q;
    EXPECT_LE(h.quantile_ms(q), exact * 1.05 * 1.001) << q;
  }
}

TEST(LatencyHistogram, ExtremesLandInTheEndBins) {
  LatencyHistogram h;
  h.add(0.0);
  h.add(-1.0);
  h.add(1e9);
  EXPECT_EQ(h.count(), 3u);
  EXPECT_LE(h.quantile_ms(0.5), 0.001);
  EXPECT_GT(h.quantile_ms(1.0), 100000.0);
}

}  // namespace
}  // namespace psoloc
