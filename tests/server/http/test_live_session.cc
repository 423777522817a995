#include "server/http/live_session.h"

#include <gtest/gtest.h>

#include <atomic>

#include "server/http/server_metrics.h"

namespace psoloc {
namespace {

std::shared_ptr<ObservedEstimate> estimate(LocalizationStatus status, Pose2 pose,
                                           double latency_ms) {
  auto e = std::make_shared<ObservedEstimate>();
  e->estimate.result.status = status;
  e->estimate.result.has_pose = true;
  e->estimate.result.pose = pose;
  e->estimate.result.compute_ms = latency_ms / 2;
  e->estimate.result.repeats = 1;
  e->latency_ms = latency_ms;
  return e;
}

class CountingSubscriber : public EstimateSubscriber {
 public:
  void estimate_available() override { ++calls; }
  std::atomic<int> calls{0};
};

TEST(LiveSession, CountsAndFeedsTheMetrics) {
  ServerMetrics metrics("v", "c");
  LiveSession live("id", "map", &metrics);
  for (int i = 0; i < 4; ++i) live.scan_received();
  live.scan_dropped();
  live.estimate_answered();
  live.estimate_ready(estimate(LocalizationStatus::kLocalized, Pose2(), 10.0));
  live.estimate_ready(estimate(LocalizationStatus::kUnverified, Pose2(), 30.0));
  const LiveStats s = live.stats();
  EXPECT_EQ(s.scans_received, 4U);
  EXPECT_EQ(s.dropped, 1U);
  EXPECT_EQ(s.answered, 1U);
  EXPECT_EQ(s.estimates, 2U);
  EXPECT_EQ(s.localized, 1U);
  EXPECT_EQ(s.repeats, 2U);
  EXPECT_DOUBLE_EQ(s.localized_fraction, 0.5);
  EXPECT_GT(s.scans_per_s, 0.0);
  EXPECT_EQ(metrics.scans_received.value(), 4U);
  EXPECT_EQ(metrics.scans_dropped.value(), 1U);
  EXPECT_EQ(metrics.scans_answered.value(), 1U);
  EXPECT_EQ(metrics.latency_seconds.snapshot().count, 2U);
}

TEST(LiveSession, LatencyPercentilesCoverTheLastWindow) {
  LiveSession live("id", "map", nullptr);
  // 1000 estimates: 1..1000 ms. Only the last kLatencyWindow count.
  for (int i = 1; i <= 1000; ++i) {
    live.estimate_ready(estimate(LocalizationStatus::kLocalized, Pose2(), static_cast<double>(i)));
  }
  const LiveStats s = live.stats();
  const double first = 1000.0 - LiveSession::kLatencyWindow + 1;
  EXPECT_NEAR(s.latency_p50_ms, (first + 1000.0) / 2, 1.0);
  EXPECT_NEAR(s.latency_p99_ms, 1000.0 - 0.01 * LiveSession::kLatencyWindow, 2.0);
}

TEST(LiveSession, TrailKeepsVerifiedPosesThatMovedAndStaysBounded) {
  LiveSession live("id", "map", nullptr);
  live.estimate_ready(estimate(LocalizationStatus::kLocalized, Pose2(0, 0, 0), 1));
  live.estimate_ready(estimate(LocalizationStatus::kLocalized, Pose2(0.001, 0, 0), 1));  // still
  live.estimate_ready(estimate(LocalizationStatus::kUnverified, Pose2(5, 5, 0), 1));  // unverified
  live.estimate_ready(estimate(LocalizationStatus::kLocalized, Pose2(0.5, 0, 0), 1));
  ASSERT_EQ(live.trail().size(), 2U);
  EXPECT_EQ(live.trail()[1].x, 0.5);
  for (size_t i = 0; i < 3 * LiveSession::kTrailCapacity; ++i) {
    live.estimate_ready(
        estimate(LocalizationStatus::kLocalized, Pose2(0.1 * static_cast<double>(i), 1, 0), 1));
  }
  const std::vector<Pose2> trail = live.trail();
  EXPECT_LE(trail.size(), LiveSession::kTrailCapacity);
  EXPECT_EQ(trail.front().x, 0.0);  // thinned, never cut: the start is still there
  EXPECT_NEAR(trail.back().x, 0.1 * (3 * LiveSession::kTrailCapacity - 1), 1e-9);
}

TEST(LiveSession, NotifiesLiveSubscribersAndForgetsGoneOnes) {
  LiveSession live("id", "map", nullptr);
  auto kept = std::make_shared<CountingSubscriber>();
  auto gone = std::make_shared<CountingSubscriber>();
  live.subscribe(kept);
  live.subscribe(gone);
  gone.reset();
  live.estimate_ready(estimate(LocalizationStatus::kLocalized, Pose2(), 1));
  EXPECT_EQ(kept->calls.load(), 1);
  EXPECT_EQ(live.subscribers(), 1U);
  ASSERT_TRUE(live.latest().has_value());
  EXPECT_EQ(live.latest()->index, 1U);
  live.closed();
  EXPECT_EQ(kept->calls.load(), 2);
  EXPECT_TRUE(live.is_closed());
  // A computation that finishes after the close changes nothing.
  live.estimate_ready(estimate(LocalizationStatus::kLocalized, Pose2(), 1));
  EXPECT_EQ(live.latest()->index, 1U);
  live.unsubscribe(kept.get());
  EXPECT_EQ(live.subscribers(), 0U);
}

}  // namespace
}  // namespace psoloc
