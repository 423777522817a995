// The session counts of bench load --ramp and how its knee is read.
#include "tools/lab/load/load_ramp.h"

#include <gtest/gtest.h>

#include <vector>

namespace psoloc {
namespace {

TEST(LoadRamp, CountsFollowTheIssuesSequence) {
  EXPECT_EQ(ramp_session_counts(120), (std::vector<size_t>{10, 20, 40, 60, 80, 100, 120}));
  EXPECT_EQ(ramp_session_counts(150),
            (std::vector<size_t>{10, 20, 40, 60, 80, 100, 120, 140, 150}));
  EXPECT_EQ(ramp_session_counts(30), (std::vector<size_t>{10, 20, 30}));
  EXPECT_EQ(ramp_session_counts(5), (std::vector<size_t>{5}));
  EXPECT_TRUE(ramp_session_counts(0).empty());
}

LoadReport step(size_t sessions, double p99_ms, uint64_t lost = 0, uint64_t dropped = 0) {
  LoadReport r;
  r.sessions = sessions;
  r.latency.count = 100;
  r.latency.p99_ms = p99_ms;
  r.lost = lost;
  r.dropped = dropped;
  return r;
}

TEST(LoadRamp, KneeIsTheLastSustainedStepBeforeTheFirstFailure) {
  const RampKnee knee =
      find_knee({step(10, 5), step(20, 9), step(40, 49.9), step(60, 51), step(80, 10)}, 50.0);
  ASSERT_TRUE(knee.sustained_sessions.has_value());
  EXPECT_EQ(*knee.sustained_sessions, 40U);
  ASSERT_TRUE(knee.first_failed.has_value());
  EXPECT_EQ(*knee.first_failed, 60U);
}

TEST(LoadRamp, DropsLossesOrErrorsEndTheRampToo) {
  EXPECT_EQ(*find_knee({step(10, 5), step(20, 5, 0, 3)}, 50.0).first_failed, 20U);
  EXPECT_EQ(*find_knee({step(10, 5), step(20, 5, 1)}, 50.0).first_failed, 20U);
  LoadReport failed = step(20, 5);
  failed.error_count = 1;
  EXPECT_EQ(*find_knee({step(10, 5), failed}, 50.0).first_failed, 20U);
  LoadReport mismatch = step(20, 5);
  mismatch.counter_mismatches = 1;
  EXPECT_EQ(*find_knee({step(10, 5), mismatch}, 50.0).first_failed, 20U);
}

TEST(LoadRamp, NoKneeWhenTheFirstStepFailsOrNoneDoes) {
  const RampKnee none = find_knee({step(10, 80)}, 50.0);
  EXPECT_FALSE(none.sustained_sessions.has_value());
  EXPECT_EQ(*none.first_failed, 10U);
  const RampKnee all = find_knee({step(10, 5), step(20, 6)}, 50.0);
  EXPECT_EQ(*all.sustained_sessions, 20U);
  EXPECT_FALSE(all.first_failed.has_value());
  // A run without a single latency sample is not sustained.
  LoadReport empty = step(10, 0);
  empty.latency.count = 0;
  EXPECT_FALSE(empty.sustained(50.0));
}

}  // namespace
}  // namespace psoloc
