// The open-loop send schedule of bench load / soak.
#include "tools/lab/load/send_schedule.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace psoloc {
namespace {

TEST(SendSchedule, BadParametersNameTheField) {
  EXPECT_NE(SendSchedule::create({0, 6.25, 10.0}).error().find("sessions"), std::string::npos);
  EXPECT_NE(SendSchedule::create({1, 0.0, 10.0}).error().find("hz"), std::string::npos);
  EXPECT_NE(SendSchedule::create({1, NAN, 10.0}).error().find("hz"), std::string::npos);
  EXPECT_NE(SendSchedule::create({1, 6.25, -1.0}).error().find("duration_s"), std::string::npos);
  EXPECT_NE(SendSchedule::create({1, 6.25, INFINITY}).error().find("duration_s"),
            std::string::npos);
  // 0.1 s at 6.25 Hz is less than one scan.
  EXPECT_NE(SendSchedule::create({1, 6.25, 0.1}).error().find("at least one scan"),
            std::string::npos);
}

TEST(SendSchedule, TwoSecondsAtTheLidarRateAreTwelveScansPerRobot) {
  Result<SendSchedule> s = SendSchedule::create({3, 6.25, 2.0});
  ASSERT_TRUE(s.ok()) << s.error();
  EXPECT_EQ(s->scans_per_session(), 12U);
  EXPECT_EQ(s->size(), 36U);
}

TEST(SendSchedule, EveryRobotKeepsItsPeriodAndThePhasesAreSpread) {
  const size_t n = 7;
  const double hz = 6.25;
  Result<SendSchedule> s = SendSchedule::create({n, hz, 3.0});
  ASSERT_TRUE(s.ok()) << s.error();
  std::vector<size_t> next_scan(n, 0);
  double previous = -1.0;
  for (size_t j = 0; j < s->size(); ++j) {
    const SendEvent e = s->event(j);
    ASSERT_LT(e.session, n);
    // Each robot's scans come in order, none skipped or repeated.
    EXPECT_EQ(e.scan, next_scan[e.session]++);
    // The merged timeline never goes back, and its events are evenly spaced.
    EXPECT_GE(e.offset_s, previous);
    EXPECT_NEAR(e.offset_s, static_cast<double>(j) / (static_cast<double>(n) * hz), 1e-12);
    previous = e.offset_s;
  }
  for (size_t r = 0; r < n; ++r) {
    EXPECT_EQ(next_scan[r], s->scans_per_session());
    // Open loop: scan k + 1 is one period after scan k, whatever happened.
    EXPECT_NEAR(s->offset_s(r, 5) - s->offset_s(r, 4), 1.0 / hz, 1e-12);
  }
  // Robot phases lie within the first period, in order.
  EXPECT_DOUBLE_EQ(s->offset_s(0, 0), 0.0);
  EXPECT_LT(s->offset_s(n - 1, 0), 1.0 / hz);
}

}  // namespace
}  // namespace psoloc
