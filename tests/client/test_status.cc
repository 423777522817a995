// Status / StatusOr and the client-side scan check.
#include "psoloc/client/status.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "client/src/proto_convert.h"

namespace psoloc::client {
namespace {

Scan good_scan() {
  Scan scan;
  Laser laser;
  laser.angle_min_rad = -1.0;
  laser.angle_increment_rad = 0.5;
  laser.range_min_m = 0.1;
  laser.range_max_m = 5.0;
  laser.ranges_m = {1.0F, 2.0F, std::numeric_limits<float>::quiet_NaN()};
  scan.lasers.push_back(laser);
  return scan;
}

TEST(Status, CarriesCodeAndMessage) {
  const Status s = make_status(StatusCode::kNotFound, "map 'lab' does not exist");
  EXPECT_FALSE(s.ok());
  EXPECT_EQ(s.to_string(), "NOT_FOUND: map 'lab' does not exist");
  EXPECT_EQ(Status::Ok().to_string(), "OK");
  StatusOr<int> value = 3;
  ASSERT_TRUE(value.ok());
  EXPECT_EQ(*value, 3);
  StatusOr<int> error = s;
  EXPECT_FALSE(error.ok());
  EXPECT_EQ(error.status().code, StatusCode::kNotFound);
}

TEST(ScanCheck, AcceptsAGoodScanWithNaNReadings) { EXPECT_TRUE(validate(good_scan()).ok()); }

TEST(ScanCheck, NamesTheBadField) {
  Scan scan = good_scan();
  scan.lasers[0].angle_increment_rad = 0.0;
  Status s = validate(scan);
  EXPECT_EQ(s.code, StatusCode::kInvalidArgument);
  // The wire's field names, as the server's rejections use them.
  EXPECT_NE(s.message.find("scan.lasers[0].angle_increment is 0"), std::string::npos) << s.message;

  scan = good_scan();
  scan.lasers[0].range_max_m = 0.05;
  EXPECT_NE(validate(scan).message.find("scan.lasers[0].range_max is 0.05"), std::string::npos);

  scan = good_scan();
  scan.lasers.clear();
  EXPECT_EQ(validate(scan).message, "scan has no lasers");

  scan = good_scan();
  scan.lasers[0].mount.theta = std::nan("");
  EXPECT_EQ(validate(scan).message, "scan.lasers[0].mount.theta is NaN");

  EXPECT_EQ(validate(OdometryDelta{std::nan(""), 0.0, 0.0}).message, "odometry.dx is NaN");
}

// The limits the server had and the SDK did not (issue 11): now the same rules.
TEST(ScanCheck, RefusesWhatTheServerRefuses) {
  Scan scan = good_scan();
  scan.lasers[0].range_max_m = 2.0e5;
  EXPECT_NE(validate(scan).message.find("scan.lasers[0].range_max is 200000"), std::string::npos);
  scan = good_scan();
  scan.lasers[0].mount.x = 150.0;
  EXPECT_NE(validate(scan).message.find("scan.lasers[0].mount is 150 m from the robot centre"),
            std::string::npos);
  scan = good_scan();
  scan.lasers[0].angle_min_rad = 1e6;
  EXPECT_NE(validate(scan).message.find("scan.lasers[0].angle_min is 1000000"), std::string::npos);
  scan = good_scan();
  scan.lasers[0].ranges_m[1] = -2.0F;
  EXPECT_EQ(validate(scan).message,
            "scan.lasers[0].ranges[1] is -2, must be >= 0 (NaN or +-inf mean no return)");
}

TEST(ScanConvert, NoReturnReadingsTravelAsTheyAre) {
  v1::Scan proto;
  to_proto(good_scan(), &proto);
  ASSERT_EQ(proto.lasers_size(), 1);
  ASSERT_EQ(proto.lasers(0).ranges_size(), 3);
  EXPECT_EQ(proto.lasers(0).ranges(0), 1.0F);
  EXPECT_TRUE(std::isnan(proto.lasers(0).ranges(2)));
  EXPECT_DOUBLE_EQ(proto.lasers(0).angle_increment(), 0.5);
}

}  // namespace
}  // namespace psoloc::client
