// Regression tests for inputs found by the fuzzers (tests/fuzz/), one per finding.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>
#include <string_view>

#include "core/io/carmen_log.h"
#include "core/scan/scan.h"

namespace psoloc {
namespace {

using ::testing::HasSubstr;

// fuzz_carmen_log (2026-12-13, 93 k executions): a FLASER reading of 1e6 m. The
// FLASER range_max is the log's largest reading, so the log parsed and every scan
// then failed validate() (range_max 1000000.125 > kMaxLaserRangeM). The input as
// found, NUL bytes and all.
constexpr char kHugeFlaserReading[] =
    "\x00# CARME\x0e 0.0 nohost 0\n"
    "ODOM 0.5 0.25 0.1 0.2 0.0 0.0 10.0 nohost 05.0\n"
    "FLASER 12 1.05 1.01 1.02 1.02 1.04 1.05 1.06 1.07 1.08 1.09 1.10 1000000.11 0.5 0.25 0.1 "
    "0.5 0.25 0.1 10.5 nohost 1\xb0.5\n"
    "NEFF 15\n"
    "ODOM 0.6 0.25 0.1 0.2 0 0 10.7 nost 10.7\n"
    "F..5\n"
    "NEFF 15\n"
    "ODOM 0.6 0.25 0.1 0.2 0 0 10.7 nohost 10.7\n"
    "F.5 4.0 2.5 2 10 20 30 1 2 0 1 2 0 0 0 \x00 2.5 4.0  20 .51\n";

TEST(CarmenLogRegressions, FlaserReadingBeyondTheRangeLimitIsAnErrorNamingIt) {
  const std::string_view text(kHugeFlaserReading, sizeof(kHugeFlaserReading) - 1);
  const Result<CarmenLog> log = parse_carmen_log(text, "fuzz.log");
  ASSERT_FALSE(log.ok());
  EXPECT_THAT(log.error(), HasSubstr("fuzz.log:3: FLASER field r_12"));
  EXPECT_THAT(log.error(), HasSubstr("beyond 100000 m"));
}

TEST(CarmenLogRegressions, RobotLaserMaxRangeBeyondTheLimitIsAnError) {
  const std::string text =
      "ROBOTLASER1 0 -0.5 1.0 0.5 200000.0 0.01 0 3 1.5 5.0 2.5 0 0 0 0 0 0 0 0 0 0 0 0 7.0 "
      "host 7.0\n";
  const Result<CarmenLog> log = parse_carmen_log(text, "big.log");
  ASSERT_FALSE(log.ok());
  EXPECT_THAT(log.error(), HasSubstr("big.log:1: ROBOTLASER1 field max_range"));
}

// fuzz_carmen_log (2026-12-14, 32 k executions): a ROBOTLASER1 line whose laser
// pose is 101 m from its robot pose parsed, and its scan failed validate() (the
// mount is limited to 100 m). The input as found.
constexpr char kFarLaserMount[] =
    "\x00ROBOTLAS\x01"
    "5.0.5 1.0 0\n"
    "ROBOTLASER1 0 1.0 1.0 0.5 5.0 0.01 0 3 1.5 4.0 2.5 0 1 2 3.1 102  1 0 0 0 0 0 7. 30";

TEST(CarmenLogRegressions, RobotLaserMountedBeyondTheLimitIsAnError) {
  const std::string_view text(kFarLaserMount, sizeof(kFarLaserMount) - 1);
  const Result<CarmenLog> log = parse_carmen_log(text, "fuzz.log");
  ASSERT_FALSE(log.ok());
  EXPECT_THAT(log.error(), HasSubstr("fuzz.log:2: ROBOTLASER1"));
  EXPECT_THAT(log.error(), HasSubstr("scan.lasers[0].mount"));
}

// fuzz_carmen_log (CI of 2026-12-23, seed 1, 45 s): a FLASER reading of -1.01 m
// parsed, and its scan then failed validate() (negative readings are refused
// everywhere; NaN and inf mean no return). The input as found, without the fuzzer's
// option byte (0x0e: the default options).
constexpr char kNegativeFlaserReading[] =
    "\x80\x00\r\n\x00"
    "0.\n"
    "FLASER 06 1.00 \r-1.01 1.02 3.03 1.04 1.05 1.06 1.07 1. 8090. 1103 1. .06 \n";

TEST(CarmenLogRegressions, NegativeFlaserReadingIsAnErrorNamingIt) {
  const std::string_view text(kNegativeFlaserReading, sizeof(kNegativeFlaserReading) - 1);
  const Result<CarmenLog> log = parse_carmen_log(text, "fuzz.log");
  ASSERT_FALSE(log.ok());
  EXPECT_THAT(log.error(), HasSubstr("fuzz.log:3: FLASER field r_2"));
  EXPECT_THAT(log.error(), HasSubstr("'-1.01' is negative"));
}

TEST(CarmenLogRegressions, NoReturnReadingsStillParseAndValidate) {
  const std::string text = "FLASER 3 nan inf 3.0 0 0 0 0 0 0 1.0 host 1.0\n";
  const Result<CarmenLog> log = parse_carmen_log(text, "edge.log");
  ASSERT_TRUE(log.ok()) << log.error();
  ASSERT_EQ(log->scans.size(), 1U);
  EXPECT_TRUE(validate(log->scans[0].scan).ok()) << validate(log->scans[0].scan).error();
}

TEST(CarmenLogRegressions, ReadingsAtTheLimitStillParseAndValidate) {
  const std::string text =
      "FLASER 3 1.0 2.0 100000 0 0 0 0 0 0 1.0 host 1.0\n"
      "FLASER 3 1.0 2.0 3.0 0 0 0 0 0 0 2.0 host 2.0\n";
  const Result<CarmenLog> log = parse_carmen_log(text, "edge.log");
  ASSERT_TRUE(log.ok()) << log.error();
  for (const LogScan& s : log->scans)
    EXPECT_TRUE(validate(s.scan).ok()) << validate(s.scan).error();
}

}  // namespace
}  // namespace psoloc
