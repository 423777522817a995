#include "ros/bridge/odometry_buffer.h"

#include <gtest/gtest.h>

#include <cmath>

namespace psoloc::bridge {
namespace {

TEST(OdometryBuffer, InterpolatesBetweenSamplesAndTakesTheShortArc) {
  OdometryBuffer buffer(10.0);
  ASSERT_TRUE(buffer.add(1.0, {0.0, 0.0, 3.0}));
  ASSERT_TRUE(buffer.add(2.0, {1.0, 2.0, -3.0}));  // +0.28 rad across the +-pi cut
  const OdometryAt at = buffer.at(1.5);
  ASSERT_EQ(at.result, OdometryLookup::kReady);
  EXPECT_DOUBLE_EQ(at.pose.x, 0.5);
  EXPECT_DOUBLE_EQ(at.pose.y, 1.0);
  const double half = (2.0 * M_PI - 6.0) / 2.0;
  EXPECT_NEAR(std::abs(at.pose.theta), 3.0 + half, 1e-12);  // pi, not 0
}

TEST(OdometryBuffer, AnExactStampReturnsThatSample) {
  OdometryBuffer buffer(10.0);
  ASSERT_TRUE(buffer.add(1.0, {1.0, 2.0, 0.3}));
  ASSERT_TRUE(buffer.add(2.0, {5.0, 2.0, 0.3}));
  const OdometryAt at = buffer.at(2.0);
  ASSERT_EQ(at.result, OdometryLookup::kReady);
  EXPECT_EQ(at.pose.x, 5.0);
}

TEST(OdometryBuffer, NeverExtrapolatesAndForgetsOldSamples) {
  OdometryBuffer buffer(1.0);
  EXPECT_EQ(buffer.at(0.0).result, OdometryLookup::kNotYet);
  for (int i = 0; i <= 10; ++i) ASSERT_TRUE(buffer.add(i * 0.5, {i * 1.0, 0.0, 0.0}));
  EXPECT_EQ(buffer.at(5.01).result, OdometryLookup::kNotYet);
  EXPECT_EQ(buffer.at(1.0).result, OdometryLookup::kTooOld);
  EXPECT_EQ(buffer.at(4.0).result, OdometryLookup::kReady);  // history_s behind the newest
}

TEST(OdometryBuffer, RefusesOutOfOrderAndNonFiniteSamples) {
  OdometryBuffer buffer(1.0);
  ASSERT_TRUE(buffer.add(2.0, {0.0, 0.0, 0.0}));
  EXPECT_FALSE(buffer.add(1.0, {1.0, 0.0, 0.0}));
  EXPECT_FALSE(buffer.add(3.0, {std::nan(""), 0.0, 0.0}));
  EXPECT_TRUE(buffer.add(2.0, {7.0, 0.0, 0.0}));  // the same stamp replaces
  EXPECT_EQ(buffer.at(2.0).pose.x, 7.0);
}

}  // namespace
}  // namespace psoloc::bridge
