#include "wire/scan_convert.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

#include "tests/support/proto_messages.h"
#include "wire/pose_convert.h"

namespace psoloc {
namespace {

using testing::simple_scan;

TEST(ScanConvert, RoundTripKeepsEveryField) {
  Scan scan;
  scan.timestamp_s = 12.5;
  Laser a;
  a.mount = Pose2(0.06, 0.0, 0.0);
  a.angle_min_rad = -0.5;
  a.angle_increment_rad = 0.07;
  a.range_min_m = 0.02;
  a.range_max_m = 5.0;
  a.ranges_m = {1.0F, std::numeric_limits<float>::infinity(), 2.5F};
  Laser b = a;
  b.mount = Pose2(0.0, 0.05, 1.5707963267948966);
  b.ranges_m = {0.3F, -std::numeric_limits<float>::infinity()};
  scan.lasers = {a, b};

  Result<Scan> back = from_proto(to_proto(scan), 12.5);
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_EQ(back->timestamp_s, 12.5);
  ASSERT_EQ(back->lasers.size(), 2U);
  for (size_t i = 0; i < 2; ++i) {
    const Laser& x = scan.lasers[i];
    const Laser& y = back->lasers[i];
    EXPECT_EQ(x.mount, y.mount);
    EXPECT_EQ(x.angle_min_rad, y.angle_min_rad);
    EXPECT_EQ(x.angle_increment_rad, y.angle_increment_rad);
    EXPECT_EQ(x.range_min_m, y.range_min_m);
    EXPECT_EQ(x.range_max_m, y.range_max_m);
    EXPECT_EQ(x.ranges_m, y.ranges_m);
  }
}

// types.proto: NaN and +-inf mean no return (REP 117), so they pass and the fitness
// skips them.
TEST(ScanConvert, NanAndInfinityAreLegalNoReturn) {
  v1::Scan scan = simple_scan(4);
  scan.mutable_lasers(0)->set_ranges(0, std::numeric_limits<float>::infinity());
  scan.mutable_lasers(0)->set_ranges(1, -std::numeric_limits<float>::infinity());
  scan.mutable_lasers(0)->set_ranges(2, std::numeric_limits<float>::quiet_NaN());
  Result<Scan> converted = from_proto(scan, 0.0);
  ASSERT_TRUE(converted.ok()) << converted.error();
  EXPECT_FALSE(converted->lasers[0].is_return(0));
  EXPECT_FALSE(converted->lasers[0].is_return(1));
  EXPECT_FALSE(converted->lasers[0].is_return(2));
  EXPECT_TRUE(converted->lasers[0].is_return(3));
}

struct BadScan {
  const char* label;
  std::function<void(v1::Scan&)> mutate;
  const char* message;
};

TEST(ScanConvert, EachInvalidFieldIsNamed) {
  const std::vector<BadScan> cases = {
      {"no lasers", [](v1::Scan& s) { s.clear_lasers(); }, "scan has no lasers"},
      {"negative range in the second laser",
       [&](v1::Scan& s) {
         *s.add_lasers() = s.lasers(0);
         s.mutable_lasers(1)->set_ranges(7, -1.0F);
       },
       "scan.lasers[1].ranges[7] is -1, must be >= 0 (NaN or +-inf mean no return)"},
      {"negative range", [](v1::Scan& s) { s.mutable_lasers(0)->set_ranges(2, -0.5F); },
       "scan.lasers[0].ranges[2] is -0.5, must be >= 0 (NaN or +-inf mean no return)"},
      {"zero increment", [](v1::Scan& s) { s.mutable_lasers(0)->set_angle_increment(0.0); },
       "scan.lasers[0].angle_increment is 0, must be > 0 and <= 6.283185307179586 rad (one "
       "turn)"},
      {"negative increment", [](v1::Scan& s) { s.mutable_lasers(0)->set_angle_increment(-0.1); },
       "scan.lasers[0].angle_increment is -0.1, must be > 0 and <= 6.283185307179586 rad (one "
       "turn)"},
      {"NaN angle_min", [](v1::Scan& s) { s.mutable_lasers(0)->set_angle_min(std::nan("")); },
       "scan.lasers[0].angle_min is NaN"},
      {"negative range_min", [](v1::Scan& s) { s.mutable_lasers(0)->set_range_min(-1.0); },
       "scan.lasers[0].range_min is -1, must be >= 0"},
      {"range_max <= range_min", [](v1::Scan& s) { s.mutable_lasers(0)->set_range_max(0.1); },
       "scan.lasers[0].range_max is 0.1, must be > range_min (0.1) and <= 100000"},
      {"range_max beyond the ceiling", [](v1::Scan& s) { s.mutable_lasers(0)->set_range_max(2e5); },
       "scan.lasers[0].range_max is 200000, must be > range_min (0.1) and <= 100000"},
      {"mount far off the robot",
       [](v1::Scan& s) { s.mutable_lasers(0)->mutable_mount()->set_x(150.0); },
       "scan.lasers[0].mount is 150 m from the robot centre, must be <= 100"},
      {"infinite mount",
       [](v1::Scan& s) {
         s.mutable_lasers(0)->mutable_mount()->set_y(std::numeric_limits<double>::infinity());
       },
       "scan.lasers[0].mount.y is inf, must be finite"},
      {"no ranges", [](v1::Scan& s) { s.mutable_lasers(0)->clear_ranges(); },
       "scan.lasers[0].ranges is empty"},
  };
  for (const BadScan& c : cases) {
    v1::Scan scan = simple_scan(8);
    c.mutate(scan);
    Result<Scan> converted = from_proto(scan, 0.0);
    ASSERT_FALSE(converted.ok()) << c.label;
    EXPECT_EQ(converted.error(), c.message) << c.label;
  }
}

TEST(ScanConvert, PathPrefixNamesTheRequestField) {
  v1::Scan scan = simple_scan(4);
  scan.mutable_lasers(0)->set_ranges(3, -2.0F);
  Result<Scan> converted = from_proto(scan, 0.0, "second");
  ASSERT_FALSE(converted.ok());
  EXPECT_EQ(converted.error(),
            "second.lasers[0].ranges[3] is -2, must be >= 0 (NaN or +-inf mean no return)");
}

TEST(ScanConvert, BeamCountSumsLasers) {
  v1::Scan scan = simple_scan(8);
  *scan.add_lasers() = simple_scan(5).lasers(0);
  EXPECT_EQ(beam_count(scan), 13U);
}

TEST(OdometryConvert, RejectsNaNAndRoundTrips) {
  v1::OdometryDelta delta = to_odometry_proto(Pose2(0.1, -0.2, 0.3));
  Result<Pose2> back = from_proto(delta, "odometry");
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(*back, Pose2(0.1, -0.2, 0.3));
  delta.set_dtheta(std::nan(""));
  Result<Pose2> bad = from_proto(delta, "odometry");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error(), "odometry.dtheta is NaN");
}

}  // namespace
}  // namespace psoloc
