#include "server/http/api_json.h"

#include <gtest/gtest.h>

#include "server/http/base64.h"

namespace psoloc {
namespace {

Scan one_laser_scan() {
  Scan scan;
  Laser laser;
  laser.mount = Pose2(0.1, 0.0, 0.0);
  laser.angle_min_rad = -M_PI / 2;
  laser.angle_increment_rad = M_PI / 2;
  laser.range_min_m = 0.1;
  laser.range_max_m = 5.0;
  laser.ranges_m = {1.0F, 2.0F, std::numeric_limits<float>::quiet_NaN(), 9.0F};
  scan.lasers.push_back(laser);
  return scan;
}

TEST(ScanEndpoints, TransformsReturnsIntoTheMapFrameAndSkipsNoReturns) {
  // Robot at (1, 2) facing +y: the laser 0.1 m ahead is at (1, 2.1).
  const std::vector<Eigen::Vector2d> points =
      scan_endpoints(one_laser_scan(), Pose2(1.0, 2.0, M_PI / 2), 0);
  ASSERT_EQ(points.size(), 2U);           // NaN and beyond range_max are no returns
  EXPECT_NEAR(points[0].x(), 2.0, 1e-9);  // beam -90 deg: to the robot's right, +x
  EXPECT_NEAR(points[0].y(), 2.1, 1e-9);
  EXPECT_NEAR(points[1].x(), 1.0, 1e-9);  // beam 0: ahead, +y
  EXPECT_NEAR(points[1].y(), 4.1, 1e-9);
}

TEST(ScanEndpoints, ThinsEvenlyToTheCap) {
  Scan scan = one_laser_scan();
  scan.lasers[0].ranges_m.assign(1000, 1.0F);
  scan.lasers[0].angle_increment_rad = 0.001;
  EXPECT_EQ(scan_endpoints(scan, Pose2(), 100).size(), 100U);
  EXPECT_EQ(scan_endpoints(scan, Pose2(), 0).size(), 1000U);
}

TEST(MapDocument, WritesWallsAsFlatCornerLists) {
  WallMap walls;
  walls.polygons.push_back({{0, 0}, {4, 0}, {4, 3}});
  walls.segments.push_back({{1, 1}, {2, 1.5}});
  EXPECT_EQ(map_document("room", walls),
            R"({"name":"room","kind":"walls","bounds":{"min":[0,0],"max":[4,3]},)"
            R"("polygons":[[0,0,4,0,4,3]],"segments":[[1,1,2,1.5]]})");
}

TEST(MapDocument, WritesAGridWithItsMetadataAndAPng) {
  OccupancyGrid grid;
  grid.width = 3;
  grid.height = 2;
  grid.resolution_m = 0.5;
  grid.origin = Pose2(-1.0, -2.0, 0.0);
  grid.cells = {0, 100, -1, 0, 0, 0};
  const std::string json = map_document("g", grid);
  EXPECT_NE(json.find(R"("kind":"grid")"), std::string::npos) << json;
  EXPECT_NE(json.find(R"("width":3,"height":2,"resolution":0.5)"), std::string::npos) << json;
  EXPECT_NE(json.find(R"("origin":{"x":-1,"y":-2,"theta":0})"), std::string::npos) << json;
  EXPECT_NE(json.find(R"("bounds":{"min":[-1,-2],"max":[0.5,-1]})"), std::string::npos) << json;
  // The PNG signature, base64-encoded.
  EXPECT_NE(json.find(R"("png":")" + base64_encode("\x89PNG\r\n\x1a\n").substr(0, 10)),
            std::string::npos)
      << json;
}

TEST(EstimateMessage, CarriesEveryFieldTheViewDraws) {
  auto observed = std::make_shared<ObservedEstimate>();
  observed->estimate.sequence = 42;
  observed->estimate.timestamp_s = 12.5;
  observed->estimate.dropped = 3;
  LocalizationResult& r = observed->estimate.result;
  r.status = LocalizationStatus::kAmbiguous;
  r.has_pose = true;
  r.pose = Pose2(1.0, 2.0, 0.5);
  r.fitness = 0.0125;
  r.repeats = 2;
  r.compute_ms = 4.25;
  r.covariance = PoseCovariance::Identity() * 0.01;
  r.hypotheses.push_back({Pose2(1.0, 2.0, 0.5), PoseCovariance::Identity() * 0.01, 5.0, 0.625});
  r.hypotheses.push_back({Pose2(3.0, 2.0, -2.6), PoseCovariance::Identity() * 0.02, 3.0, 0.375});
  observed->scan = one_laser_scan();
  observed->latency_ms = 6.5;
  LiveStats stats;
  stats.scans_received = 50;
  const std::string json = estimate_message("abc", LiveEstimate{7, observed}, 2, stats);
  for (const char* expected :
       {R"("type":"estimate")", R"("session":"abc")", R"("index":7)", R"("sequence":42)",
        R"("timestamp":12.5)", R"("status":"AMBIGUOUS")", R"("pose":{"x":1,"y":2,"theta":0.5})",
        R"("covariance":[0.01,0,0,0,0.01,0,0,0,0.01])",
        R"({"pose":{"x":3,"y":2,"theta":-2.6},"covariance":[0.02,0,0,0,0.02,0,0,0,0.02],)"
        R"("evidence":3,"share":0.375})",
        R"("fitness":0.0125)", R"("repeats":2)", R"("compute_ms":4.25)", R"("latency_ms":6.5)",
        R"("dropped":3)", R"("skipped":2)", R"("stats":{"scans_received":50,)"}) {
    EXPECT_NE(json.find(expected), std::string::npos) << expected << " in " << json;
  }
  // Two returns at millimetres, from the robot pose.
  EXPECT_NE(json.find(R"("scan":[)"), std::string::npos);
}

TEST(EstimateMessage, WithoutAPoseHasNullPoseAndNoEndpoints) {
  auto observed = std::make_shared<ObservedEstimate>();
  observed->scan = one_laser_scan();
  const std::string json = estimate_message("s", LiveEstimate{1, observed}, 0, LiveStats{});
  EXPECT_NE(
      json.find(
          R"("status":"NEED_MORE_DATA","pose":null,"covariance":null,"hypotheses":[],"scan":[])"),
      std::string::npos)
      << json;
}

TEST(Base64, EncodesWithPadding) {
  EXPECT_EQ(base64_encode(""), "");
  EXPECT_EQ(base64_encode("f"), "Zg==");
  EXPECT_EQ(base64_encode("fo"), "Zm8=");
  EXPECT_EQ(base64_encode("foo"), "Zm9v");
  EXPECT_EQ(base64_encode("foobar"), "Zm9vYmFy");
  EXPECT_EQ(base64_encode(std::string("\xff\x00\xfe", 3)), "/wD+");
}

}  // namespace
}  // namespace psoloc
