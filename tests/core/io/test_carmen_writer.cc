#include "core/io/carmen_writer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include <unistd.h>

#include "core/sim/simulation.h"
#include "tests/support/pose_matchers.h"

namespace psoloc {
namespace {

using ::psoloc::testing::PoseNear;

CarmenLog simulated_log() {
  SimulationConfig config;
  config.pcl_percent = 5.0;
  config.odometry.slip = true;
  config.odometry.drift = true;
  config.steps_between = 1;
  config.start_time_s = 1000.25;
  config.step_period_s = 0.5;
  config.seed = 17;
  const Result<SimulationResult> sim = run_simulation(config);
  EXPECT_TRUE(sim.ok()) << sim.error();
  return sim.ok() ? sim->log : CarmenLog{};
}

void expect_same(const CarmenLog& a, const CarmenLog& b) {
  ASSERT_EQ(a.scans.size(), b.scans.size());
  for (size_t i = 0; i < a.scans.size(); ++i) {
    const LogScan& x = a.scans[i];
    const LogScan& y = b.scans[i];
    EXPECT_NEAR(x.timestamp_s, y.timestamp_s, 1e-6);
    EXPECT_THAT(y.odometry, PoseNear(x.odometry, 2e-6, 2e-6));
    ASSERT_EQ(x.true_pose.has_value(), y.true_pose.has_value());
    if (x.true_pose) {
      EXPECT_THAT(*y.true_pose, PoseNear(*x.true_pose, 2e-6, 2e-6));
    }
    ASSERT_EQ(x.scan.lasers.size(), y.scan.lasers.size());
    for (size_t l = 0; l < x.scan.lasers.size(); ++l) {
      const Laser& p = x.scan.lasers[l];
      const Laser& q = y.scan.lasers[l];
      EXPECT_THAT(q.mount, PoseNear(p.mount, 5e-6, 5e-6));
      EXPECT_NEAR(q.angle_min_rad, p.angle_min_rad, 1e-9);
      EXPECT_NEAR(q.angle_increment_rad, p.angle_increment_rad, 1e-9);
      EXPECT_NEAR(q.range_max_m, p.range_max_m, 1e-4);
      ASSERT_EQ(p.ranges_m.size(), q.ranges_m.size());
      for (size_t r = 0; r < p.ranges_m.size(); ++r) {
        EXPECT_EQ(p.is_return(r), q.is_return(r))
            << "scan " << i << " laser " << l << " beam " << r;
        if (p.is_return(r)) {
          EXPECT_NEAR(p.ranges_m[r], q.ranges_m[r], 6e-5);  // %.4f plus float rounding
        }
      }
    }
  }
}

TEST(CarmenWriter, RobotLaserRoundTrip) {
  const CarmenLog log = simulated_log();
  ASSERT_EQ(log.scans.size(), 13u);
  const Result<std::string> text = format_carmen_log(log);
  ASSERT_TRUE(text.ok()) << text.error();
  const Result<CarmenLog> back = parse_carmen_log(*text, "sim.log");
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_EQ(back->odometry_records, log.scans.size());
  expect_same(log, *back);
}

TEST(CarmenWriter, LineLayout) {
  const CarmenLog log = simulated_log();
  CarmenWriteOptions options;
  options.comments = {"psoloc simulate --seed 17"};
  const Result<std::string> text = format_carmen_log(log, options);
  ASSERT_TRUE(text.ok());
  EXPECT_EQ(text->rfind("# psoloc simulate --seed 17\nODOM 0.800000 0.700000 0.000000 ", 0), 0u)
      << text->substr(0, 120);
  // Per scan: ODOM, three ROBOTLASER1 (one per Pepper laser), TRUEPOS.
  size_t odom = 0, laser = 0, truepos = 0;
  size_t pos = 0;
  while (pos < text->size()) {
    const size_t end = text->find('\n', pos);
    const std::string line = text->substr(pos, end - pos);
    odom += line.rfind("ODOM ", 0) == 0;
    laser += line.rfind("ROBOTLASER1 ", 0) == 0;
    truepos += line.rfind("TRUEPOS ", 0) == 0;
    pos = end + 1;
  }
  EXPECT_EQ(odom, 13u);
  EXPECT_EQ(laser, 39u);
  EXPECT_EQ(truepos, 13u);
}

TEST(CarmenWriter, FlaserRoundTrip) {
  SimulationConfig config;
  config.layout = flaser180_lidar_layout();
  config.pcl_percent = 1.0;
  const Result<SimulationResult> sim = run_simulation(config);
  ASSERT_TRUE(sim.ok()) << sim.error();
  CarmenWriteOptions options;
  options.laser_record = CarmenLaserRecord::kFlaser;
  const Result<std::string> text = format_carmen_log(sim->log, options);
  ASSERT_TRUE(text.ok()) << text.error();
  CarmenReadOptions read;
  read.flaser_range_max_m = 80.0;
  const Result<CarmenLog> back = parse_carmen_log(*text, "sim.clf", read);
  ASSERT_TRUE(back.ok()) << back.error();
  expect_same(sim->log, *back);
}

TEST(CarmenWriter, FlaserRejectsMultiLaserScans) {
  const Result<SimulationResult> sim = run_simulation(SimulationConfig{});
  ASSERT_TRUE(sim.ok());
  CarmenWriteOptions options;
  options.laser_record = CarmenLaserRecord::kFlaser;
  const Result<std::string> text = format_carmen_log(sim->log, options);
  ASSERT_FALSE(text.ok());
  EXPECT_NE(text.error().find("scans[0]"), std::string::npos) << text.error();
}

TEST(CarmenWriter, RejectsNonFinite) {
  CarmenLog log = simulated_log();
  log.scans[2].odometry.x = NAN;
  const Result<std::string> text = format_carmen_log(log);
  ASSERT_FALSE(text.ok());
  EXPECT_EQ(text.error(), "scans[2].odometry is not finite");
}

TEST(CarmenWriter, WritesFileAndReadsBack) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() /
                                     ("psoloc_writer_" + std::to_string(::getpid()) + ".log");
  const CarmenLog log = simulated_log();
  ASSERT_TRUE(write_carmen_log(log, path).ok());
  const Result<CarmenLog> back = read_carmen_log(path);
  std::filesystem::remove(path);
  ASSERT_TRUE(back.ok()) << back.error();
  expect_same(log, *back);
  EXPECT_FALSE(write_carmen_log(log, "/nonexistent/dir/x.log").ok());
}

}  // namespace
}  // namespace psoloc
