// A log's scans at the poses recorded with them, in the log's order: what map build
// builds from.

#include "core/io/log_posed_scans.h"

#include <gtest/gtest.h>

namespace psoloc {
namespace {

TEST(LogPosedScans, EachScanAtItsRecordedPoseInOrder) {
  CarmenLog log;
  for (int i = 0; i < 3; ++i) {
    LogScan s;
    s.index = static_cast<size_t>(i);
    s.odometry = Pose2(i, -i, 0.1 * i);
    s.scan.timestamp_s = 10.0 + i;
    s.true_pose = Pose2(100, 100, 0);  // ground truth: not what the scan was recorded with
    log.scans.push_back(s);
  }
  const std::vector<PosedScan> posed = posed_scans(log);
  ASSERT_EQ(posed.size(), 3U);
  for (size_t i = 0; i < posed.size(); ++i) {
    EXPECT_EQ(posed[i].pose.x, static_cast<double>(i));
    EXPECT_EQ(posed[i].pose.theta, 0.1 * static_cast<double>(i));
    EXPECT_EQ(posed[i].scan.timestamp_s, 10.0 + static_cast<double>(i));
  }
  EXPECT_TRUE(posed_scans(CarmenLog{}).empty());
}

}  // namespace
}  // namespace psoloc
