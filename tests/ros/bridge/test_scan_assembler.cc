#include "ros/bridge/scan_assembler.h"

#include <gtest/gtest.h>

#include <cmath>

namespace psoloc::bridge {
namespace {

LaserReading reading(size_t laser, double stamp, float range) {
  LaserReading r;
  r.laser_index = laser;
  r.stamp_s = stamp;
  r.laser.angle_increment_rad = 0.1;
  r.laser.range_max_m = 10.0;
  r.laser.mount = {0.1 * static_cast<double>(laser), 0.0, 0.0};
  r.laser.ranges_m = {range};
  return r;
}

TEST(ScanAssembler, SingleLaserEmitsEveryMessage) {
  ScanAssembler assembler(1, 0.0);
  const std::vector<AssembledScan> out = assembler.add(reading(0, 1.0, 2.0f));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].scan.timestamp_s, 1.0);
  EXPECT_EQ(out[0].missing_lasers, 0u);
  ASSERT_EQ(out[0].scan.lasers.size(), 1u);
  EXPECT_EQ(out[0].scan.lasers[0].ranges_m[0], 2.0f);
}

TEST(ScanAssembler, ThreeLasersInAnyOrderMakeOneScanInTopicOrder) {
  ScanAssembler assembler(3, 0.01);
  EXPECT_TRUE(assembler.add(reading(2, 1.005, 3.0f)).empty());
  EXPECT_TRUE(assembler.add(reading(0, 1.000, 1.0f)).empty());
  const std::vector<AssembledScan> out = assembler.add(reading(1, 1.008, 2.0f));
  ASSERT_EQ(out.size(), 1u);
  ASSERT_EQ(out[0].scan.lasers.size(), 3u);
  EXPECT_EQ(out[0].scan.lasers[0].ranges_m[0], 1.0f);
  EXPECT_EQ(out[0].scan.lasers[1].ranges_m[0], 2.0f);
  EXPECT_EQ(out[0].scan.lasers[2].ranges_m[0], 3.0f);
  EXPECT_DOUBLE_EQ(out[0].scan.lasers[2].mount.x, 0.2);  // each laser keeps its mount
  EXPECT_DOUBLE_EQ(out[0].scan.timestamp_s, 1.000);      // the earliest stamp
  EXPECT_EQ(assembler.stats().complete, 1u);
}

TEST(ScanAssembler, ALaserThatStaysSilentGivesAPartialScanWhenTheNextArrives) {
  ScanAssembler assembler(2, 0.01);
  EXPECT_TRUE(assembler.add(reading(0, 1.0, 1.0f)).empty());
  // Laser 1 never sends for t=1.0; laser 0's next message closes that group.
  const std::vector<AssembledScan> out = assembler.add(reading(0, 1.16, 1.5f));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].missing_lasers, 1u);
  EXPECT_EQ(out[0].scan.lasers.size(), 1u);
  EXPECT_EQ(out[0].scan.timestamp_s, 1.0);
  // The new group completes normally.
  const std::vector<AssembledScan> next = assembler.add(reading(1, 1.161, 2.5f));
  ASSERT_EQ(next.size(), 1u);
  EXPECT_EQ(next[0].missing_lasers, 0u);
  EXPECT_EQ(assembler.stats().partial, 1u);
  EXPECT_EQ(assembler.stats().complete, 1u);
}

TEST(ScanAssembler, LateMessagesOfAClosedScanAreDroppedAsStale) {
  ScanAssembler assembler(2, 0.01);
  (void)assembler.add(reading(0, 1.0, 1.0f));
  ASSERT_EQ(assembler.add(reading(1, 1.005, 1.0f)).size(), 1u);
  EXPECT_TRUE(assembler.add(reading(0, 1.002, 1.0f)).empty());  // older than that scan
  EXPECT_TRUE(assembler.add(reading(0, 0.5, 1.0f)).empty());
  EXPECT_EQ(assembler.stats().stale, 2u);
}

TEST(ScanAssembler, TheSameLaserTwiceInOneWindowClosesTheGroup) {
  ScanAssembler assembler(2, 0.5);
  (void)assembler.add(reading(0, 1.0, 1.0f));
  const std::vector<AssembledScan> out = assembler.add(reading(0, 1.1, 2.0f));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].scan.lasers[0].ranges_m[0], 1.0f);
  const std::optional<AssembledScan> rest = assembler.flush();
  ASSERT_TRUE(rest.has_value());
  EXPECT_EQ(rest->scan.lasers[0].ranges_m[0], 2.0f);
  EXPECT_FALSE(assembler.flush().has_value());
}

TEST(ScanAssembler, IgnoresAnUnknownLaserAndANonFiniteStamp) {
  ScanAssembler assembler(1, 0.0);
  EXPECT_TRUE(assembler.add(reading(3, 1.0, 1.0f)).empty());
  EXPECT_TRUE(assembler.add(reading(0, std::nan(""), 1.0f)).empty());
  EXPECT_FALSE(assembler.flush().has_value());
}

}  // namespace
}  // namespace psoloc::bridge
