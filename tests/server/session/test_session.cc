#include "server/session/session.h"

#include <gtest/gtest.h>

#include <boost/asio/thread_pool.hpp>

#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include "server/session/session_tap.h"
#include "tests/server/server_test_support.h"
#include "tests/server/session/session_test_sink.h"
#include "tests/support/pose_matchers.h"

namespace psoloc {
namespace {

using testing::FakeLocalizer;
using testing::FakeLog;
using testing::Gate;
using testing::PoseNear;
using testing::RecordingSink;

class SessionTest : public ::testing::Test {
 protected:
  std::shared_ptr<Session> make_session(std::shared_ptr<Gate> gate = nullptr) {
    return std::make_shared<Session>("0123456789abcdef0123456789abcdef", "room", default_preset(),
                                     std::make_unique<FakeLocalizer>(log_, std::move(gate)),
                                     pool_.get_executor());
  }
  static ScanRequest scan(uint64_t sequence, const Pose2& delta) {
    Scan s;
    s.timestamp_s = static_cast<double>(sequence);
    return ScanRequest{sequence, static_cast<double>(sequence), s, delta, {}, {}};
  }
  void TearDown() override { pool_.join(); }

  boost::asio::thread_pool pool_{2};
  std::shared_ptr<FakeLog> log_ = std::make_shared<FakeLog>();
};

TEST_F(SessionTest, CoalescesPendingScansAndComposesOdometry) {
  auto gate = std::make_shared<Gate>(0);
  auto session = make_session(gate);
  auto sink = std::make_shared<RecordingSink>();
  sink->bind(session);
  ASSERT_TRUE(session->attach(sink).ok());

  const Pose2 d1(0.1, 0.0, 0.0), d2(0.2, 0.0, 0.3), d3(0.1, 0.05, -0.2), d4(0.3, 0.0, 0.5);
  session->submit(scan(1, d1));
  ASSERT_TRUE(gate->wait_for_waiters(1));  // scan 1 is computing and held
  session->submit(scan(2, d2));            // pending
  session->submit(scan(3, d3));            // replaces 2
  session->submit(scan(4, d4));            // replaces 3
  gate->open();
  ASSERT_TRUE(sink->wait_for(2));
  // The sink records an estimate before acknowledging it: wait for the last acknowledgement.
  ASSERT_TRUE(testing::wait_until_idle(*session));

  const std::vector<Estimate> estimates = sink->estimates();
  ASSERT_EQ(estimates.size(), 2U);
  EXPECT_EQ(estimates[0].sequence, 1U);
  EXPECT_EQ(estimates[0].dropped, 0U);
  EXPECT_EQ(estimates[1].sequence, 4U);
  EXPECT_EQ(estimates[1].dropped, 2U);
  {
    std::lock_guard<std::mutex> lock(log_->mutex);
    ASSERT_EQ(log_->deltas.size(), 2U);
    EXPECT_THAT(log_->deltas[1], PoseNear(d2 * d3 * d4, 1e-12, 1e-12));
    EXPECT_EQ(log_->timestamps[1], 4.0);
  }
  // The fake dead-reckons from scan 1: no motion was lost to coalescing.
  EXPECT_THAT(estimates[1].result.pose, PoseNear(d2 * d3 * d4, 1e-12, 1e-12));
  const SessionCounters counters = session->info().counters;
  EXPECT_EQ(counters.scans, 4U);
  EXPECT_EQ(counters.answered, 2U);
  EXPECT_EQ(counters.dropped, 2U);
  EXPECT_EQ(counters.localized, 2U);
  EXPECT_EQ(counters.scans, counters.answered + counters.dropped);
}

// The line logged at close: what the operator wants to know about a finished run.
TEST_F(SessionTest, SummaryHasScansRateLocalizedShareLatencyAndPreset) {
  auto session = std::make_shared<Session>(
      "0123456789abcdef0123456789abcdef", "room", default_preset(),
      std::make_unique<FakeLocalizer>(log_, nullptr), pool_.get_executor(), nullptr, "building");
  EXPECT_NE(session->summary().find("scans=0 "), std::string::npos) << session->summary();
  auto sink = std::make_shared<RecordingSink>();
  sink->bind(session);
  ASSERT_TRUE(session->attach(sink).ok());
  for (uint64_t i = 1; i <= 3; ++i) {
    session->submit(scan(i, Pose2()));
    ASSERT_TRUE(sink->wait_for(i));
    ASSERT_TRUE(testing::wait_until_idle(*session));
    std::this_thread::sleep_for(std::chrono::milliseconds(20));  // scans 20+ ms apart
  }
  const std::string summary = session->summary();
  EXPECT_NE(summary.find("map=room preset=building scans=3 "), std::string::npos) << summary;
  EXPECT_NE(summary.find("localized_pct=100.0"), std::string::npos) << summary;
  EXPECT_NE(summary.find("dropped=0"), std::string::npos) << summary;
  // 3 scans 20+ ms apart: 2 intervals, so the rate is below 50 Hz and above 0.
  const size_t at = summary.find("rate_hz=");
  ASSERT_NE(at, std::string::npos);
  const double rate_hz = std::stod(summary.substr(at + 8));
  EXPECT_GT(rate_hz, 0.0);
  EXPECT_LT(rate_hz, 50.0);
  EXPECT_NE(summary.find("latency_p50_ms="), std::string::npos) << summary;
  EXPECT_NE(summary.find("latency_p99_ms="), std::string::npos) << summary;
}

TEST_F(SessionTest, EstimatesWithoutAStreamAreCountedInTheNextOne) {
  auto session = make_session();
  session->submit(scan(1, Pose2()));
  ASSERT_TRUE(testing::wait_until_idle(*session));
  auto sink = std::make_shared<RecordingSink>();
  sink->bind(session);
  ASSERT_TRUE(session->attach(sink).ok());
  session->submit(scan(2, Pose2(0.1, 0, 0)));
  ASSERT_TRUE(sink->wait_for(1));
  EXPECT_EQ(sink->estimates()[0].sequence, 2U);
  EXPECT_EQ(sink->estimates()[0].dropped, 1U);  // scan 1's estimate reached nobody
}

TEST_F(SessionTest, OneStreamAtATime) {
  auto session = make_session();
  auto first = std::make_shared<RecordingSink>();
  auto second = std::make_shared<RecordingSink>();
  ASSERT_TRUE(session->attach(first).ok());
  EXPECT_EQ(session->attach(second).error_code(), grpc::StatusCode::FAILED_PRECONDITION);
  session->detach(second.get());  // not attached: no effect
  EXPECT_TRUE(session->attached());
  session->detach(first.get());
  EXPECT_FALSE(session->attached());
  EXPECT_TRUE(session->attach(second).ok());
}

TEST_F(SessionTest, CloseFinishesTheStreamAndReleasesTheLocalizer) {
  auto session = make_session();
  auto sink = std::make_shared<RecordingSink>();
  ASSERT_TRUE(session->attach(sink).ok());
  session->close(grpc::Status(grpc::StatusCode::ABORTED, "closed"));
  ASSERT_TRUE(sink->finished().has_value());
  EXPECT_EQ(sink->finished()->error_code(), grpc::StatusCode::ABORTED);
  EXPECT_TRUE(testing::eventually([&] {
    std::lock_guard<std::mutex> lock(log_->mutex);
    return log_->destroyed == 1;
  }));
  session->submit(scan(1, Pose2()));  // ignored: no localizer, no crash
  EXPECT_TRUE(session->closed());
  EXPECT_EQ(session->attach(sink).error_code(), grpc::StatusCode::NOT_FOUND);
}

// What the operator's view hears, in order.
class RecordingTap : public SessionTap {
 public:
  void scan_received() override {}
  void scan_rejected() override {}
  void scan_dropped() override {}
  void estimate_answered() override {}
  void estimate_ready(std::shared_ptr<const ObservedEstimate> estimate) override {
    record("estimate " + std::to_string(estimate->estimate.sequence));
  }
  void closed() override { record("closed"); }
  std::vector<std::string> events() {
    std::lock_guard<std::mutex> lock(mutex_);
    return events_;
  }

 private:
  void record(std::string event) {
    std::lock_guard<std::mutex> lock(mutex_);
    events_.push_back(std::move(event));
  }
  std::mutex mutex_;
  std::vector<std::string> events_;
};

// A client that closes its session as soon as it holds the estimate it waited for.
class ClosesOnReceiptSink : public RecordingSink {
 public:
  bool deliver(const Estimate& estimate) override {
    RecordingSink::deliver(estimate);
    if (auto session = session_.lock()) session->close(grpc::Status::OK);
    return true;
  }
  void bind_closing(const std::shared_ptr<Session>& session) { session_ = session; }

 private:
  std::weak_ptr<Session> session_;
};

TEST_F(SessionTest, TheTapGetsTheEstimateTheClientHeldBeforeItHearsOfTheClose) {
  auto tap = std::make_shared<RecordingTap>();
  auto session = std::make_shared<Session>(
      "0123456789abcdef0123456789abcdef", "room", default_preset(),
      std::make_unique<FakeLocalizer>(log_, nullptr), pool_.get_executor(), tap, "default");
  auto sink = std::make_shared<ClosesOnReceiptSink>();
  sink->bind_closing(session);
  ASSERT_TRUE(session->attach(sink).ok());
  session->submit(scan(1, Pose2()));
  ASSERT_TRUE(sink->wait_for(1));
  ASSERT_TRUE(testing::eventually([&] { return tap->events().size() == 2; }));
  EXPECT_EQ(tap->events(), (std::vector<std::string>{"estimate 1", "closed"}));
  session->submit(scan(2, Pose2()));  // after the close: computed by nobody, heard by nobody
  pool_.join();
  EXPECT_EQ(tap->events().size(), 2U);
}

}  // namespace
}  // namespace psoloc
