// The soak's RSS flatness check (the soak itself runs in soak/test_soak_ci.cc).
#include "tools/lab/load/soak_run.h"

#include <gtest/gtest.h>

#include <vector>

namespace psoloc {
namespace {

std::vector<RssSample> samples(const std::vector<std::pair<double, uint64_t>>& points) {
  std::vector<RssSample> out;
  for (auto [t, kib] : points) out.push_back(RssSample{t, kib, 0, 0});
  return out;
}

TEST(SoakRss, GrowthDuringTheWarmUpIsAllowed) {
  const RssVerdict v = check_rss_flat(
      samples({{5, 1000}, {10, 5000}, {15, 10000}, {20, 10500}, {25, 9800}}), 15.0, 10.0);
  EXPECT_TRUE(v.flat) << v.message;
  EXPECT_EQ(v.baseline_kib, 10000U);
  EXPECT_EQ(v.samples_after_warmup, 3U);
  EXPECT_NEAR(v.max_deviation_percent, 5.0, 1e-9);
}

TEST(SoakRss, SteadyGrowthAfterTheWarmUpIsNotFlat) {
  const RssVerdict v = check_rss_flat(samples({{15, 10000}, {20, 10600}, {25, 11200}}), 15.0, 10.0);
  EXPECT_FALSE(v.flat);
  EXPECT_NEAR(v.max_deviation_percent, 12.0, 1e-9);
  EXPECT_NE(v.message.find("12.0 %"), std::string::npos) << v.message;
}

TEST(SoakRss, ShrinkingCountsAsMovingToo) {
  EXPECT_FALSE(check_rss_flat(samples({{0, 10000}, {5, 8500}}), 0.0, 10.0).flat);
}

TEST(SoakRss, TooFewSamplesAfterTheWarmUpIsNotAPass) {
  const RssVerdict v = check_rss_flat(samples({{5, 1000}, {60, 1000}}), 30.0, 10.0);
  EXPECT_FALSE(v.flat);
  EXPECT_NE(v.message.find("need >= 2"), std::string::npos) << v.message;
}

}  // namespace
}  // namespace psoloc
