// Axis ticks: round linear steps (1, 2, 5 x 10^k), log ticks at powers of ten
// (with 2x and 5x over few decades), labels with just the decimals the step needs.

#include "tools/psoloc/render/ticks.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace psoloc {
namespace {

bool is_round(double v) {
  if (v == 0.0) return true;
  const double m = std::abs(v) / std::pow(10.0, std::floor(std::log10(std::abs(v)) + 1e-12));
  for (const double r : {1.0, 2.0, 5.0}) {
    if (std::abs(m - r) < 1e-9) return true;
  }
  return false;
}

TEST(Ticks, LinearTicksAreRoundMultiplesInsideTheRange) {
  const std::vector<double> ticks = nice_ticks(-0.37, 4.21, 6);
  ASSERT_GE(ticks.size(), 4u);
  const double step = ticks[1] - ticks[0];
  EXPECT_TRUE(is_round(step)) << step;
  for (size_t i = 0; i < ticks.size(); ++i) {
    EXPECT_GE(ticks[i], -0.37 - 1e-9);
    EXPECT_LE(ticks[i], 4.21 + 1e-9);
    EXPECT_NEAR(std::remainder(ticks[i], step), 0.0, 1e-9) << ticks[i];
    if (i > 0) {
      EXPECT_NEAR(ticks[i] - ticks[i - 1], step, 1e-9);
    }
  }
  // 0 is exactly 0, never -1e-17.
  EXPECT_NE(std::find(ticks.begin(), ticks.end(), 0.0), ticks.end());
}

TEST(Ticks, NiceStepPicksOneTwoOrFive) {
  EXPECT_DOUBLE_EQ(nice_step(0.0, 10.0, 5), 2.0);
  EXPECT_DOUBLE_EQ(nice_step(0.0, 1.0, 5), 0.2);
  EXPECT_DOUBLE_EQ(nice_step(0.0, 47.0, 5), 10.0);
  EXPECT_DOUBLE_EQ(nice_step(0.0, 0.03, 6), 0.005);
}

TEST(Ticks, LogTicksArePowersOfTenAndRoundValues) {
  const std::vector<double> wide = log_ticks(0.003, 40.0);
  EXPECT_EQ(wide, (std::vector<double>{0.01, 0.1, 1.0, 10.0}));
  const std::vector<double> narrow = log_ticks(0.015, 0.3);
  ASSERT_GE(narrow.size(), 3u);
  for (const double v : narrow) EXPECT_TRUE(is_round(v)) << v;
  EXPECT_NE(std::find(narrow.begin(), narrow.end(), 0.1), narrow.end());
  // Less than one 1-2-5 step inside: still at least two round ticks.
  const std::vector<double> tight = log_ticks(0.021, 0.029);
  ASSERT_GE(tight.size(), 2u);
  for (const double v : tight) {
    EXPECT_GE(v, 0.021);
    EXPECT_LE(v, 0.029);
  }
  EXPECT_TRUE(log_ticks(-1.0, 2.0).empty());
}

TEST(Ticks, LabelsCarryTheDecimalsOfTheStep) {
  EXPECT_EQ(tick_label(2.0, 0.5), "2.0");
  EXPECT_EQ(tick_label(2.5, 0.5), "2.5");
  EXPECT_EQ(tick_label(10.0, 5.0), "10");
  EXPECT_EQ(tick_label(0.05, 0.05), "0.05");
  EXPECT_EQ(tick_label(0.0, 0.25), "0.00");
}

}  // namespace
}  // namespace psoloc
