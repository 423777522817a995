// Nearest-rank percentiles and the latency summary of the network benchmarks.
#include "tools/lab/load/latency_stats.h"

#include <gtest/gtest.h>

#include <vector>

#include "core/common/sample_stats.h"

namespace psoloc {
namespace {

TEST(LatencyStats, NearestRankPercentilesOfOneToHundred) {
  std::vector<double> values;
  for (int i = 100; i >= 1; --i) values.push_back(i);  // unsorted on purpose
  const LatencySummary s = summarize_latencies(values);
  EXPECT_EQ(s.count, 100U);
  EXPECT_DOUBLE_EQ(s.p50_ms, 50.0);
  EXPECT_DOUBLE_EQ(s.p90_ms, 90.0);
  EXPECT_DOUBLE_EQ(s.p99_ms, 99.0);
  EXPECT_DOUBLE_EQ(s.max_ms, 100.0);
  EXPECT_DOUBLE_EQ(s.mean_ms, 50.5);
}

// The ranks themselves are core/common/sample_stats' (and its tests'); this is the
// percent scale the benches speak.
TEST(LatencyStats, PercentileTakesPercentsOfTheNearestRankQuantile) {
  const std::vector<double> sorted = {1.0, 2.0, 10.0};
  for (const double q : {0.0, 33.0, 34.0, 50.0, 67.0, 100.0}) {
    EXPECT_DOUBLE_EQ(percentile_sorted(sorted, q), nearest_rank_quantile_sorted(sorted, q / 100.0))
        << "q = " << q;
  }
}

TEST(LatencyStats, P99OfATailIsTheTail) {
  // 98 fast samples and 2 slow ones: p99 must see the tail, p50 must not.
  std::vector<double> values(98, 1.0);
  values.push_back(80.0);
  values.push_back(90.0);
  const LatencySummary s = summarize_latencies(values);
  EXPECT_DOUBLE_EQ(s.p50_ms, 1.0);
  EXPECT_DOUBLE_EQ(s.p99_ms, 80.0);
  EXPECT_DOUBLE_EQ(s.max_ms, 90.0);
}

TEST(LatencyStats, NoSamplesGiveZeros) {
  const LatencySummary s = summarize_latencies({});
  EXPECT_EQ(s.count, 0U);
  EXPECT_EQ(s.p99_ms, 0.0);
  EXPECT_EQ(percentile_sorted({}, 50.0), 0.0);
  EXPECT_NE(to_string(s).find("n = 0"), std::string::npos);
}

TEST(LatencyStats, OneSampleIsEveryPercentile) {
  const LatencySummary s = summarize_latencies({3.5});
  EXPECT_DOUBLE_EQ(s.p50_ms, 3.5);
  EXPECT_DOUBLE_EQ(s.p99_ms, 3.5);
  EXPECT_DOUBLE_EQ(s.max_ms, 3.5);
}

}  // namespace
}  // namespace psoloc
