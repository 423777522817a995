#include "core/common/sample_stats.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace psoloc {
namespace {

TEST(SampleStats, NearestRankQuantileIsAlwaysAMeasuredSample) {
  const std::vector<double> sorted = {1.0, 2.0, 10.0};
  EXPECT_DOUBLE_EQ(nearest_rank_quantile_sorted(sorted, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(nearest_rank_quantile_sorted(sorted, 0.33), 1.0);
  EXPECT_DOUBLE_EQ(nearest_rank_quantile_sorted(sorted, 0.34), 2.0);
  EXPECT_DOUBLE_EQ(nearest_rank_quantile_sorted(sorted, 0.5), 2.0);
  EXPECT_DOUBLE_EQ(nearest_rank_quantile_sorted(sorted, 0.67), 10.0);
  EXPECT_DOUBLE_EQ(nearest_rank_quantile_sorted(sorted, 1.0), 10.0);
  EXPECT_DOUBLE_EQ(nearest_rank_quantile_sorted(sorted, 2.5), 10.0);  // clamped
  EXPECT_DOUBLE_EQ(nearest_rank_quantile_sorted(sorted, -1.0), 1.0);
}

TEST(SampleStats, UnsortedQuantileEqualsTheSortedOne) {
  const std::vector<double> values = {9.0, 1.0, 7.0, 3.0, 5.0, 2.0, 8.0};
  std::vector<double> sorted = values;
  std::sort(sorted.begin(), sorted.end());
  for (const double q : {0.0, 0.1, 0.5, 0.9, 0.99, 1.0}) {
    EXPECT_DOUBLE_EQ(nearest_rank_quantile(values, q), nearest_rank_quantile_sorted(sorted, q))
        << "q = " << q;
  }
}

TEST(SampleStats, NoSamplesGiveNaN) {
  EXPECT_TRUE(std::isnan(nearest_rank_quantile_sorted({}, 0.5)));
  EXPECT_TRUE(std::isnan(nearest_rank_quantile({}, 0.5)));
  EXPECT_TRUE(std::isnan(median({})));
  EXPECT_TRUE(std::isnan(median({std::numeric_limits<double>::quiet_NaN()})));
}

TEST(SampleStats, MedianOfTheFiniteSamples) {
  EXPECT_DOUBLE_EQ(median({3.0, 1.0, 2.0}), 2.0);
  EXPECT_DOUBLE_EQ(median({4.0, 1.0, 3.0, 2.0}), 2.5);  // mean of the middle two
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_DOUBLE_EQ(median({1.0, std::nan(""), 5.0, inf, 3.0}), 3.0);
}

}  // namespace
}  // namespace psoloc
