// The simulated robots of the network benchmarks: a closed loop, continuous odometry.
#include "tools/lab/load/robot_log.h"

#include <gtest/gtest.h>

#include "tests/support/pose_matchers.h"

namespace psoloc {
namespace {

using psoloc::testing::PoseNear;

TEST(RobotLog, OneLapOfDeltasClosesTheLoop) {
  Result<RobotLog> log = RobotLog::create({});
  ASSERT_TRUE(log.ok()) << log.error();
  ASSERT_GT(log->loop_size(), 20U);
  // Composing the motion of one full lap brings the robot back where it started,
  // so cycling the loop never injects a jump.
  Pose2 pose;
  for (size_t k = 1; k <= log->loop_size(); ++k) pose = pose * log->delta(k);
  EXPECT_THAT(pose, PoseNear(Pose2(), 1e-9, 1e-9));
  // No step is a teleport: every step is under 0.5 m.
  for (size_t k = 1; k <= log->loop_size(); ++k) {
    const Pose2 d = log->delta(k);
    EXPECT_LT(std::hypot(d.x, d.y), 0.5) << "step " << k;
  }
  EXPECT_THAT(log->delta(0), PoseNear(Pose2(), 0.0, 0.0));
}

TEST(RobotLog, CoreAndSdkScansCarryTheSameReadingsAndFreshTimestamps) {
  RobotLogParams params;
  params.start_step = 5;
  params.period_s = 0.16;
  Result<RobotLog> log = RobotLog::create(params);
  ASSERT_TRUE(log.ok()) << log.error();
  const size_t k = log->loop_size() + 3;  // second lap
  const Scan core = log->scan(k);
  const client::Scan& sdk = log->sdk_scan(k);
  EXPECT_DOUBLE_EQ(core.timestamp_s, static_cast<double>(k) * 0.16);
  EXPECT_DOUBLE_EQ(sdk.timestamp_s, core.timestamp_s);
  ASSERT_EQ(sdk.lasers.size(), core.lasers.size());
  for (size_t l = 0; l < core.lasers.size(); ++l) {
    EXPECT_EQ(sdk.lasers[l].ranges_m, core.lasers[l].ranges_m);
    EXPECT_DOUBLE_EQ(sdk.lasers[l].angle_increment_rad, core.lasers[l].angle_increment_rad);
  }
  const client::OdometryDelta d = log->sdk_delta(k);
  EXPECT_DOUBLE_EQ(d.dx_m, log->delta(k).x);
  EXPECT_DOUBLE_EQ(d.dtheta_rad, log->delta(k).theta);
}

TEST(RobotLog, SeedsGiveDifferentRobotsAndTheSameSeedTheSameOne) {
  RobotLogParams a;
  a.seed = 3;
  RobotLogParams b;
  b.seed = 4;
  Result<RobotLog> la = RobotLog::create(a);
  Result<RobotLog> la2 = RobotLog::create(a);
  Result<RobotLog> lb = RobotLog::create(b);
  ASSERT_TRUE(la.ok() && la2.ok() && lb.ok());
  EXPECT_EQ(la->scan(7).lasers[0].ranges_m, la2->scan(7).lasers[0].ranges_m);
  EXPECT_NE(la->scan(7).lasers[0].ranges_m, lb->scan(7).lasers[0].ranges_m);
}

TEST(RobotLog, BadParametersNameTheField) {
  RobotLogParams params;
  params.period_s = 0.0;
  EXPECT_NE(RobotLog::create(params).error().find("period_s"), std::string::npos);
  params = {};
  params.steps_between = -1;
  EXPECT_NE(RobotLog::create(params).error().find("steps_between"), std::string::npos);
}

// Three FLASER scans along a short drive, as a recorded log gives them.
CarmenLog three_scan_log() {
  const std::string text =
      "FLASER 4 1.0 2.0 3.0 4.0 0 0 0 0.0 0.0 0.0 1.0 host 1.0\n"
      "FLASER 4 1.1 2.1 3.1 4.1 0 0 0 0.3 0.0 0.1 1.2 host 1.2\n"
      "FLASER 4 1.2 2.2 3.2 4.2 0 0 0 0.5 0.2 0.3 1.4 host 1.4\n";
  Result<CarmenLog> log = parse_carmen_log(text, "three.clf");
  EXPECT_TRUE(log.ok()) << log.error();
  return log.ok() ? std::move(log).value() : CarmenLog{};
}

TEST(RobotLog, AReplayedLogIsAClosedLoopForwardAndBack) {
  Result<std::shared_ptr<const RobotTrack>> track = RobotTrack::from_log(three_scan_log());
  ASSERT_TRUE(track.ok()) << track.error();
  // 0, 1, 2, then back through 1: the next lap starts at 0 again.
  ASSERT_EQ((*track)->scans.size(), 4U);
  EXPECT_FLOAT_EQ((*track)->scans[3].lasers[0].ranges_m[0], 1.1F);
  Result<RobotLog> log = RobotLog::replay(*track, 0, 0.2);
  ASSERT_TRUE(log.ok()) << log.error();
  Pose2 pose;
  for (size_t k = 1; k <= log->loop_size(); ++k) pose = pose * log->delta(k);
  EXPECT_THAT(pose, PoseNear(Pose2(), 1e-9, 1e-9));
  // The step back from scan 2 to scan 1 undoes the step forward.
  EXPECT_THAT(log->delta(2) * log->delta(3), PoseNear(Pose2(), 1e-9, 1e-9));
}

TEST(RobotLog, ReplayingRobotsShareTheTrackFromTheirOwnOffsets) {
  Result<std::shared_ptr<const RobotTrack>> track = RobotTrack::from_log(three_scan_log());
  ASSERT_TRUE(track.ok()) << track.error();
  Result<RobotLog> a = RobotLog::replay(*track, 0, 0.2);
  Result<RobotLog> b = RobotLog::replay(*track, 2, 0.2);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(a->sdk_scan(2).lasers[0].ranges_m, b->sdk_scan(0).lasers[0].ranges_m);
  EXPECT_DOUBLE_EQ(b->sdk_scan(3).timestamp_s, 0.6);
  EXPECT_FALSE(RobotTrack::from_log(CarmenLog{}).ok());
  EXPECT_NE(RobotLog::replay(*track, 0, 0.0).error().find("period_s"), std::string::npos);
}

}  // namespace
}  // namespace psoloc
