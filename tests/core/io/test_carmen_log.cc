#include "core/io/carmen_log.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "tests/support/pose_matchers.h"
#include "tests/support/shared_data.h"

namespace psoloc {
namespace {

using namespace std::string_literals;

using ::psoloc::testing::PoseNear;
using ::testing::HasSubstr;

// "FLASER n r.. x y theta ox oy otheta ts host logger_ts", ranges 1.00, 1.01, ...
std::string flaser_line(int n, double ts, double odom_x = 1.0, double max_reading = 0.0) {
  std::string line = "FLASER "s + std::to_string(n);
  for (int i = 0; i < n; ++i) {
    const double r = (i == 3 && max_reading > 0.0) ? max_reading : 1.0 + 0.01 * i;
    line += " "s + std::to_string(r);
  }
  line += " 9 9 0.5 "s + std::to_string(odom_x) + " 2.0 0.25 "s + std::to_string(ts) + " nohost "s +
          std::to_string(ts) + "\n";
  return line;
}

// A 3-beam ROBOTLASER1 at laser pose `l` and robot pose `r`.
std::string robotlaser_line(const Pose2& l, const Pose2& r, double ts) {
  char buffer[512];
  std::snprintf(buffer, sizeof buffer,
                "ROBOTLASER1 0 -0.5 1.0 0.5 5.0 0.01 0 3 1.5 5.0 2.5 0 %.6f %.6f %.6f %.6f %.6f "
                "%.6f 0 0 0 0 0 %.6f host %.6f\n",
                l.x, l.y, l.theta, r.x, r.y, r.theta, ts, ts);
  return buffer;
}

Result<CarmenLog> parse(const std::string& text, const CarmenReadOptions& options = {}) {
  return parse_carmen_log(text, "test.clf", options);
}

TEST(CarmenLog, ReadsOdomAndFlaser) {
  const std::string text =
      "# CARMEN Logfile\n"
      "PARAM robot_frontlaser_offset 0.0 nohost 0\n"
      "\n"
      "ODOM 0.5 0.25 0.1 0.2 0.0 0.0 10.0 nohost 10.0\n"s +
      flaser_line(180, 10.5, 1.0, 81.83) + "NEFF 15\n"s +
      "ODOM 0.6 0.25 0.1 0.2 0.0 0.0 10.7 nohost 10.7\n"s + flaser_line(180, 11.0, 1.5);
  const Result<CarmenLog> log = parse(text);
  ASSERT_TRUE(log.ok()) << log.error();
  EXPECT_EQ(log->odometry_records, 2u);
  ASSERT_EQ(log->scans.size(), 2u);
  const LogScan& s = log->scans[0];
  EXPECT_EQ(s.index, 0u);
  EXPECT_EQ(s.line, 5u);
  EXPECT_DOUBLE_EQ(s.timestamp_s, 10.5);
  EXPECT_DOUBLE_EQ(s.scan.timestamp_s, 10.5);
  EXPECT_THAT(s.odometry, PoseNear(Pose2(1.0, 2.0, 0.25), 1e-12, 1e-12));
  EXPECT_FALSE(s.true_pose.has_value());
  ASSERT_EQ(s.scan.lasers.size(), 1u);
  const Laser& laser = s.scan.lasers[0];
  ASSERT_EQ(laser.ranges_m.size(), 180u);
  EXPECT_FLOAT_EQ(laser.ranges_m[10], 1.10f);
  EXPECT_DOUBLE_EQ(laser.angle_min_rad, -kPi / 2.0);
  EXPECT_DOUBLE_EQ(laser.angle_increment_rad, kPi / 180.0);
  EXPECT_THAT(laser.mount, PoseNear(Pose2(), 0.0, 0.0));
  EXPECT_EQ(log->scans[1].index, 1u);
  EXPECT_THAT(log->scans[1].odometry, PoseNear(Pose2(1.5, 2.0, 0.25), 1e-12, 1e-12));
}

TEST(CarmenLog, FlaserBeamIncrementDependsOnCount) {
  for (const auto& [n, increment] : std::vector<std::pair<int, double>>{{180, kPi / 180},
                                                                        {360, kPi / 360},
                                                                        {181, kPi / 180},
                                                                        {361, kPi / 360},
                                                                        {91, kPi / 90}}) {
    const Result<CarmenLog> log = parse(flaser_line(n, 1.0));
    ASSERT_TRUE(log.ok()) << log.error();
    EXPECT_DOUBLE_EQ(log->scans[0].scan.lasers[0].angle_increment_rad, increment) << "n=" << n;
    EXPECT_DOUBLE_EQ(log->scans[0].scan.lasers[0].angle_min_rad, -kPi / 2.0);
  }
}

TEST(CarmenLog, FlaserMaxReadingIsNoReturn) {
  const Result<CarmenLog> log = parse(flaser_line(180, 1.0, 1.0, 81.83) + flaser_line(180, 2.0));
  ASSERT_TRUE(log.ok()) << log.error();
  for (const LogScan& s : log->scans) {
    EXPECT_NEAR(s.scan.lasers[0].range_max_m, 81.83, 1e-5);  // post-fixed for every scan
  }
  const Laser& first = log->scans[0].scan.lasers[0];
  EXPECT_FALSE(first.is_return(3));
  EXPECT_TRUE(first.is_return(4));
}

TEST(CarmenLog, FlaserRangeMaxOption) {
  CarmenReadOptions options;
  options.flaser_range_max_m = 1.5;
  options.flaser_range_min_m = 0.1;
  const Result<CarmenLog> log = parse(flaser_line(180, 1.0), options);
  ASSERT_TRUE(log.ok()) << log.error();
  const Laser& laser = log->scans[0].scan.lasers[0];
  EXPECT_DOUBLE_EQ(laser.range_max_m, 1.5);
  EXPECT_DOUBLE_EQ(laser.range_min_m, 0.1);
  EXPECT_TRUE(laser.is_return(49));   // 1.49
  EXPECT_FALSE(laser.is_return(50));  // 1.50
}

TEST(CarmenLog, RejectsBadReadOptions) {
  CarmenReadOptions options;
  options.flaser_range_max_m = -1.0;
  EXPECT_FALSE(parse(flaser_line(180, 1.0), options).ok());
  options.flaser_range_max_m = 2.0;
  options.flaser_range_min_m = 3.0;
  EXPECT_FALSE(parse(flaser_line(180, 1.0), options).ok());
}

TEST(CarmenLog, RobotLaserSingle) {
  const Pose2 robot(1.0, 2.0, kPi / 2.0);
  const Pose2 mount(0.1, 0.0, 0.0);
  const Result<CarmenLog> log = parse(robotlaser_line(robot * mount, robot, 3.0));
  ASSERT_TRUE(log.ok()) << log.error();
  ASSERT_EQ(log->scans.size(), 1u);
  const LogScan& s = log->scans[0];
  EXPECT_THAT(s.odometry, PoseNear(robot, 1e-6, 1e-6));  // %.6f in the line
  ASSERT_EQ(s.scan.lasers.size(), 1u);
  const Laser& laser = s.scan.lasers[0];
  EXPECT_THAT(laser.mount, PoseNear(mount, 1e-6, 1e-6));
  EXPECT_DOUBLE_EQ(laser.angle_min_rad, -0.5);
  EXPECT_DOUBLE_EQ(laser.angle_increment_rad, 0.5);
  EXPECT_DOUBLE_EQ(laser.range_max_m, 5.0);
  EXPECT_DOUBLE_EQ(laser.beam_angle(2), 0.5);
  EXPECT_TRUE(laser.is_return(0));
  EXPECT_FALSE(laser.is_return(1));  // 5.0 = max_range: no return
}

TEST(CarmenLog, ConsecutiveRobotLasersWithSameTimestampAreOneScan) {
  const Pose2 robot(1.0, -1.0, 0.3);
  const Pose2 front(0.06, 0.0, 0.0);
  const Pose2 left(0.0, 0.05, kPi / 2.0);
  const Pose2 right(0.0, -0.05, -kPi / 2.0);
  const std::string text =
      robotlaser_line(robot * front, robot, 5.0) + robotlaser_line(robot * left, robot, 5.0) +
      robotlaser_line(robot * right, robot, 5.0) +
      robotlaser_line(robot * front, robot, 6.0) +  // new time: new scan
      "ODOM 0 0 0 0 0 0 6.5 h 6.5\n"s + robotlaser_line(robot * front, robot, 6.5) +
      "ODOM 0 0 0 0 0 0 6.5 h 6.5\n"s +
      robotlaser_line(robot * left, robot, 6.5);  // not consecutive
  const Result<CarmenLog> log = parse(text);
  ASSERT_TRUE(log.ok()) << log.error();
  ASSERT_EQ(log->scans.size(), 4u);
  ASSERT_EQ(log->scans[0].scan.lasers.size(), 3u);
  EXPECT_THAT(log->scans[0].scan.lasers[0].mount, PoseNear(front, 1e-6, 1e-6));
  EXPECT_THAT(log->scans[0].scan.lasers[1].mount, PoseNear(left, 1e-6, 1e-6));
  EXPECT_THAT(log->scans[0].scan.lasers[2].mount, PoseNear(right, 1e-6, 1e-6));
  EXPECT_EQ(log->scans[0].line, 1u);
  EXPECT_EQ(log->scans[1].scan.lasers.size(), 1u);
  EXPECT_EQ(log->scans[1].line, 4u);
  EXPECT_EQ(log->scans[2].scan.lasers.size(), 1u);
  EXPECT_EQ(log->scans[3].scan.lasers.size(), 1u);
}

TEST(CarmenLog, RobotLaserWithRemissions) {
  const std::string text =
      "ROBOTLASER1 0 -0.5 1.0 0.5 5.0 0.01 1 3 1.5 4.0 2.5 3 10 20 30 "
      "1 2 0 1 2 0 0 0 0 0 0 7.0 host 7.0\n";
  const Result<CarmenLog> log = parse(text);
  ASSERT_TRUE(log.ok()) << log.error();
  ASSERT_EQ(log->scans.size(), 1u);
  EXPECT_FLOAT_EQ(log->scans[0].scan.lasers[0].ranges_m[2], 2.5f);
  EXPECT_THAT(log->scans[0].odometry, PoseNear(Pose2(1, 2, 0), 1e-12, 1e-12));
}

TEST(CarmenLog, TruePosAttachesToScanWithinOneMillisecond) {
  const std::string text = flaser_line(180, 1.0) + "TRUEPOS 3 4 0.5 1 2 0.25 1.0005 h 1.0005\n"s +
                           flaser_line(180, 2.0) + "TRUEPOS 5 6 0.5 1 2 0.25 2.002 h 2.002\n"s +
                           "TRUEPOS 7 8 -0.5 1 2 0.25 2.9992 h 2.9992\n"s + flaser_line(180, 3.0);
  const Result<CarmenLog> log = parse(text);
  ASSERT_TRUE(log.ok()) << log.error();
  ASSERT_EQ(log->scans.size(), 3u);
  ASSERT_TRUE(log->scans[0].true_pose.has_value());
  EXPECT_THAT(*log->scans[0].true_pose, PoseNear(Pose2(3, 4, 0.5), 1e-12, 1e-12));
  EXPECT_FALSE(log->scans[1].true_pose.has_value());  // 2 ms off
  ASSERT_TRUE(log->scans[2].true_pose.has_value());   // TRUEPOS before the scan also counts
  EXPECT_THAT(*log->scans[2].true_pose, PoseNear(Pose2(7, 8, -0.5), 1e-12, 1e-12));
}

TEST(CarmenLog, TruePosPicksTheNearest) {
  const std::string text = "TRUEPOS 1 1 0 0 0 0 0.9996 h 0\n"s + flaser_line(180, 1.0) +
                           "TRUEPOS 2 2 0 0 0 0 1.0001 h 0\n";
  const Result<CarmenLog> log = parse(text);
  ASSERT_TRUE(log.ok()) << log.error();
  ASSERT_TRUE(log->scans[0].true_pose.has_value());
  EXPECT_THAT(*log->scans[0].true_pose, PoseNear(Pose2(2, 2, 0), 1e-12, 1e-12));
}

TEST(CarmenLog, HandlesCrLfAndTabs) {
  std::string text = "ODOM\t1 2 0.5 0 0 0 1.0 h 1.0\r\n# comment\r\n\r\n";
  text += flaser_line(180, 1.5, 1.0);
  text.back() = '\r';  // the laser line ends in CRLF too
  text.push_back('\n');
  const Result<CarmenLog> log = parse(text);
  ASSERT_TRUE(log.ok()) << log.error();
  EXPECT_EQ(log->odometry_records, 1u);
  EXPECT_EQ(log->scans.size(), 1u);
}

TEST(CarmenLog, MaxScansStopsEarly) {
  CarmenReadOptions options;
  options.max_scans = 2;
  const Result<CarmenLog> log =
      parse(flaser_line(180, 1.0) + flaser_line(180, 2.0) + flaser_line(180, 3.0) + "garbage?\n",
            options);
  ASSERT_TRUE(log.ok()) << log.error();
  EXPECT_EQ(log->scans.size(), 2u);
}

TEST(CarmenLog, BadNumberNamesFileLineAndField) {
  std::string bad = flaser_line(180, 1.0);
  const size_t pos = bad.find(" 1.360000");  // r_37 = 1.36
  ASSERT_NE(pos, std::string::npos);
  bad.replace(pos, 9, " abc");
  const Result<CarmenLog> log = parse("# header\n"s + flaser_line(180, 0.5) + bad);
  ASSERT_FALSE(log.ok());
  EXPECT_EQ(log.error(), "test.clf:3: FLASER field r_37: 'abc' is not a number");
}

TEST(CarmenLog, WrongFieldCountIsReported) {
  std::string line = flaser_line(180, 1.0);
  // Drop the last 41 fields: 191 - 41 = 150.
  for (int i = 0; i < 41; ++i) line = line.substr(0, line.find_last_of(' '));
  const Result<CarmenLog> log = parse(line + "\n");
  ASSERT_FALSE(log.ok());
  EXPECT_EQ(log.error(), "test.clf:1: FLASER: expected 191 fields for n=180, got 150");
}

TEST(CarmenLog, OtherErrorsNameTheField) {
  struct Case {
    std::string text;
    std::string expected;
  };
  const std::vector<Case> cases = {
      {"ODOM 1 2 x 0 0 0 1.0 h 1.0\n", "test.clf:1: ODOM field theta: 'x' is not a number"},
      {"ODOM 1 2 3\n", "test.clf:1: ODOM: expected 10 fields, got 4"},
      {"ODOM 1 2 3 0 0 0 nan h 1\n", "test.clf:1: ODOM field ipc_timestamp: 'nan' is not finite"},
      {"FLASER -3 1 2\n", "test.clf:1: FLASER field n: '-3' is not a count (0..1000000)"},
      {"FLASER 0 1 2 3 4 5 6 7 h 7\n", "test.clf:1: FLASER field n: must be >= 1"},
      {"TRUEPOS 1 2 3 4 5 6 q h 1\n",
       "test.clf:1: TRUEPOS field ipc_timestamp: 'q' is not a number"},
      {"ROBOTLASER1 0 -0.5 1.0 0 5.0 0.01 0 1 1.5 0 0 0 0 0 0 0 0 0 0 0 0 1.0 h 1.0\n",
       "test.clf:1: ROBOTLASER1 field angular_res: must be > 0"},
      {"ROBOTLASER1 0 -0.5 1.0 0.5 5.0 0.01 0 3 1.5\n",
       "test.clf:1: ROBOTLASER1: expected 13 fields through n_remissions for n=3, got 10"},
      {"ROBOTLASER1 0 -0.5 1.0 0.5 5.0 0.01 0 1 1.5 0 0 0 0 0 0 y 0 0 0 0 0 1.0 h 1.0\n",
       "test.clf:1: ROBOTLASER1 field robot_theta: 'y' is not a number"},
  };
  for (const Case& c : cases) {
    const Result<CarmenLog> log = parse(c.text);
    ASSERT_FALSE(log.ok()) << c.text;
    EXPECT_EQ(log.error(), c.expected) << c.text;
  }
}

TEST(CarmenLog, OdometryDeltas) {
  CarmenLog log;
  log.scans.resize(3);
  log.scans[0].odometry = Pose2(1, 1, kPi / 2);
  log.scans[1].odometry = Pose2(1, 2, kPi / 2);
  log.scans[2].odometry = Pose2(1, 2, 0);
  const std::vector<Pose2> deltas = odometry_deltas(log);
  ASSERT_EQ(deltas.size(), 3u);
  EXPECT_THAT(deltas[0], PoseNear(Pose2(), 0.0, 0.0));
  EXPECT_THAT(deltas[1], PoseNear(Pose2(1, 0, 0), 1e-12, 1e-12));  // 1 m ahead in robot frame
  EXPECT_THAT(deltas[2], PoseNear(Pose2(0, 0, -kPi / 2), 1e-12, 1e-12));
  EXPECT_TRUE(odometry_deltas(CarmenLog{}).empty());
}

TEST(CarmenLog, ReadsGzipAndXzFiles) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("psoloc_carmen_"s + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string text =
      "ODOM 0 0 0 0 0 0 1 h 1\n"s + flaser_line(180, 1.0) + flaser_line(180, 2.0);
  for (const std::string tool : {"gzip", "xz"}) {
    const fs::path path = dir / ("log_"s + tool + ".clf");
    std::ofstream(path) << text;
    const std::string command = tool + " -f '"s + path.string() + "' 2>/dev/null";
    if (std::system(command.c_str()) != 0) continue;  // the tool is missing
    const std::string compressed = path.string() + (tool == "gzip" ? ".gz" : ".xz");
    const Result<CarmenLog> log = read_carmen_log(compressed);
    ASSERT_TRUE(log.ok()) << log.error();
    EXPECT_EQ(log->scans.size(), 2u) << tool;
    EXPECT_EQ(log->odometry_records, 1u) << tool;
  }
  fs::remove_all(dir);
}

TEST(CarmenLog, EmptyLogIsAnErrorNamingTheFile) {
  Result<CarmenLog> empty = parse_carmen_log("", "robot.log");
  ASSERT_FALSE(empty.ok());
  EXPECT_EQ(empty.error(),
            "robot.log: empty, expected a CARMEN log with FLASER or ROBOTLASER1 laser records");
  Result<CarmenLog> comments = parse_carmen_log("# nothing here\n\n", "robot.log");
  ASSERT_FALSE(comments.ok());
  EXPECT_NE(comments.error().find("robot.log: no laser scans"), std::string::npos)
      << comments.error();
  Result<CarmenLog> odometry_only =
      parse_carmen_log("ODOM 0 0 0 0 0 0 1.0 host 1.0\n", "robot.log");
  ASSERT_FALSE(odometry_only.ok());
  EXPECT_NE(odometry_only.error().find("no laser scans"), std::string::npos)
      << odometry_only.error();
}

TEST(CarmenLog, TumFileIsRefusedAsAnotherFormat) {
  Result<CarmenLog> tum = parse_carmen_log(
      "1.000000 0.5 0.25 0 0 0 0.0 1.0\n1.100000 0.6 0.25 0 0 0 0.0 1.0\n", "truth.tum");
  ASSERT_FALSE(tum.ok());
  EXPECT_NE(tum.error().find("truth.tum: no laser scans, expected a CARMEN log"), std::string::npos)
      << tum.error();
  EXPECT_NE(tum.error().find("line 1 starts with '1.000000'"), std::string::npos) << tum.error();
}

TEST(CarmenLog, MissingFileFailsNamingIt) {
  const Result<CarmenLog> log = read_carmen_log("/nonexistent/dir/intel.clf");
  ASSERT_FALSE(log.ok());
  EXPECT_THAT(log.error(), HasSubstr("intel.clf"));
}

// Real datasets (shared/data/README.md section 3).

TEST(CarmenLogData, IntelBenchmarkCounts) {
  PSOLOC_REQUIRE_SHARED_FILE("data/kuemmerle_slam_benchmark/intel.clf.xz");
  const Result<CarmenLog> log =
      read_carmen_log(::psoloc::testing::shared_file("data/kuemmerle_slam_benchmark/intel.clf.xz"));
  ASSERT_TRUE(log.ok()) << log.error();
  EXPECT_EQ(log->scans.size(), 13631u);
  EXPECT_EQ(log->odometry_records, 26915u);
  const Laser& laser = log->scans[0].scan.lasers[0];
  EXPECT_EQ(laser.ranges_m.size(), 180u);
  EXPECT_NEAR(laser.range_max_m, 81.83, 1e-4);
  EXPECT_NEAR(log->scans.front().timestamp_s, 976052857.34, 0.01);
  EXPECT_NEAR(log->scans.back().timestamp_s, 976055548.62, 0.01);
  // About 2.8 % of Intel's readings are no-return (README); the rest are >= 0.20 m.
  size_t total = 0;
  size_t no_return = 0;
  float min_return = 1e9f;
  for (const LogScan& s : log->scans) {
    const Laser& l = s.scan.lasers[0];
    for (size_t i = 0; i < l.ranges_m.size(); ++i) {
      ++total;
      if (!l.is_return(i)) {
        ++no_return;
      } else {
        min_return = std::min(min_return, l.ranges_m[i]);
      }
    }
  }
  EXPECT_NEAR(static_cast<double>(no_return) / static_cast<double>(total), 0.028, 0.002);
  EXPECT_NEAR(min_return, 0.20f, 0.005f);
  EXPECT_FALSE(log->scans[0].true_pose.has_value());
}

TEST(CarmenLogData, AcesBenchmarkCounts) {
  PSOLOC_REQUIRE_SHARED_FILE("data/kuemmerle_slam_benchmark/aces.clf.xz");
  const Result<CarmenLog> log =
      read_carmen_log(::psoloc::testing::shared_file("data/kuemmerle_slam_benchmark/aces.clf.xz"));
  ASSERT_TRUE(log.ok()) << log.error();
  EXPECT_EQ(log->scans.size(), 7374u);
  EXPECT_EQ(log->odometry_records, 7375u);
  EXPECT_NEAR(log->scans[0].scan.lasers[0].range_max_m, 50.00, 1e-4);
}

TEST(CarmenLogData, IntelGfsCorrectedSkipsParamAndNeff) {
  PSOLOC_REQUIRE_SHARED_FILE("data/stachniss_gfs_corrected/intel-corrected.log.gz");
  const Result<CarmenLog> log = read_carmen_log(
      ::psoloc::testing::shared_file("data/stachniss_gfs_corrected/intel-corrected.log.gz"));
  ASSERT_TRUE(log.ok()) << log.error();
  EXPECT_EQ(log->scans.size(), 910u);
  EXPECT_EQ(log->odometry_records, 14541u);
  EXPECT_EQ(log->scans[0].scan.lasers[0].ranges_m.size(), 180u);
}

TEST(CarmenLogData, MaxScansOnRealLog) {
  PSOLOC_REQUIRE_SHARED_FILE("data/kuemmerle_slam_benchmark/intel.clf.xz");
  CarmenReadOptions options;
  options.max_scans = 100;
  const Result<CarmenLog> log = read_carmen_log(
      ::psoloc::testing::shared_file("data/kuemmerle_slam_benchmark/intel.clf.xz"), options);
  ASSERT_TRUE(log.ok()) << log.error();
  EXPECT_EQ(log->scans.size(), 100u);
}

}  // namespace
}  // namespace psoloc
