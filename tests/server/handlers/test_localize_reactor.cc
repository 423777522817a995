// The Localize stream over a real in-process server: estimates, backpressure
// coalescing, re-attach after a cancelled stream, one stream per session.

#include <gtest/gtest.h>

#include "tests/server/server_test_support.h"
#include "tests/support/pose_matchers.h"

namespace psoloc {
namespace {

using testing::FakeLog;
using testing::Gate;
using testing::localize_request;
using testing::PoseNear;
using testing::ServerHarness;

using Stream = grpc::ClientReaderWriter<v1::LocalizeRequest, v1::PoseEstimate>;

class LocalizeStreamTest : public ::testing::Test {
 protected:
  void start(std::shared_ptr<Gate> gate = nullptr) {
    ServerOptions options;
    options.localizer_factory = testing::fake_factory(log_, std::move(gate));
    harness_ = std::make_unique<ServerHarness>(options);
    ASSERT_TRUE(harness_->ok()) << harness_->error();
    ASSERT_TRUE(harness_->put_map(testing::room_map("room")).ok());
    grpc::Status status;
    id_ = harness_->create_session("room", &status);
    ASSERT_TRUE(status.ok()) << status.error_message();
  }
  std::unique_ptr<Stream> open(grpc::ClientContext* context) {
    return harness_->sessions().Localize(context);
  }

  std::shared_ptr<FakeLog> log_ = std::make_shared<FakeLog>();
  std::unique_ptr<ServerHarness> harness_;
  std::string id_;
};

TEST_F(LocalizeStreamTest, AnswersEveryScanInOrderAndEndsOk) {
  start();
  grpc::ClientContext context;
  auto stream = open(&context);
  for (uint64_t seq = 1; seq <= 3; ++seq) {
    ASSERT_TRUE(stream->Write(localize_request(seq == 1 ? id_ : "", seq, 0.1)));
    v1::PoseEstimate estimate;
    ASSERT_TRUE(stream->Read(&estimate));
    EXPECT_EQ(estimate.sequence(), seq);
    EXPECT_EQ(estimate.status(), v1::STATUS_LOCALIZED);
    EXPECT_EQ(estimate.dropped(), 0U);
    EXPECT_NEAR(estimate.pose().x(), 0.1 * static_cast<double>(seq - 1), 1e-12);
  }
  stream->WritesDone();
  v1::PoseEstimate extra;
  EXPECT_FALSE(stream->Read(&extra));
  EXPECT_TRUE(stream->Finish().ok());
  const v1::SessionInfo info = harness_->get_session(id_);
  EXPECT_EQ(info.counters().scans(), 3U);
  EXPECT_EQ(info.counters().answered(), 3U);
  EXPECT_EQ(info.counters().localized(), 3U);
}

TEST_F(LocalizeStreamTest, BackpressureCoalescesAndComposesOdometry) {
  auto gate = std::make_shared<Gate>(0);
  start(gate);
  grpc::ClientContext context;
  auto stream = open(&context);
  ASSERT_TRUE(stream->Write(localize_request(id_, 1, 0.0)));
  ASSERT_TRUE(gate->wait_for_waiters(1));  // scan 1 is held in compute
  // Scans 2..5 arrive while it computes: 2 waits, 3, 4 and 5 replace it in turn.
  for (uint64_t seq = 2; seq <= 5; ++seq) {
    ASSERT_TRUE(stream->Write(localize_request("", seq, 0.1, 0.2)));
  }
  ASSERT_TRUE(
      testing::eventually([&] { return harness_->get_session(id_).counters().scans() == 5; }));
  gate->open();
  v1::PoseEstimate first, second;
  ASSERT_TRUE(stream->Read(&first));
  ASSERT_TRUE(stream->Read(&second));
  EXPECT_EQ(first.sequence(), 1U);
  EXPECT_EQ(first.dropped(), 0U);
  EXPECT_EQ(second.sequence(), 5U);
  EXPECT_EQ(second.dropped(), 3U);
  // Four deltas of (0.1, 0, 0.2) composed in SE(2): the motion of scans 2..5.
  Pose2 expected;
  for (int i = 0; i < 4; ++i) expected = expected * Pose2(0.1, 0.0, 0.2);
  EXPECT_THAT(Pose2(second.pose().x(), second.pose().y(), second.pose().theta()),
              PoseNear(expected, 1e-9, 1e-9));
  stream->WritesDone();
  EXPECT_TRUE(stream->Finish().ok());
  const v1::SessionCounters counters = harness_->get_session(id_).counters();
  EXPECT_EQ(counters.scans(), counters.answered() + counters.dropped());
  EXPECT_EQ(counters.dropped(), 3U);
}

TEST_F(LocalizeStreamTest, SessionOutlivesACancelledStreamAndReattaches) {
  start();
  {
    grpc::ClientContext context;
    auto stream = open(&context);
    ASSERT_TRUE(stream->Write(localize_request(id_, 1, 0.0)));
    v1::PoseEstimate estimate;
    ASSERT_TRUE(stream->Read(&estimate));
    context.TryCancel();
    EXPECT_EQ(stream->Finish().error_code(), grpc::StatusCode::CANCELLED);
  }
  ASSERT_TRUE(
      testing::eventually([&] { return harness_->get_session(id_).state() == v1::SESSION_OPEN; }));
  grpc::ClientContext context;
  auto stream = open(&context);
  ASSERT_TRUE(stream->Write(localize_request(id_, 2, 0.25)));
  v1::PoseEstimate estimate;
  ASSERT_TRUE(stream->Read(&estimate));
  EXPECT_EQ(estimate.sequence(), 2U);
  EXPECT_NEAR(estimate.pose().x(), 0.25, 1e-12);  // the same localizer carried on
  stream->WritesDone();
  EXPECT_TRUE(stream->Finish().ok());
  std::lock_guard<std::mutex> lock(log_->mutex);
  EXPECT_EQ(log_->instances, 1);
}

TEST_F(LocalizeStreamTest, SecondConcurrentStreamIsRefused) {
  start();
  grpc::ClientContext first_context;
  auto first = open(&first_context);
  ASSERT_TRUE(first->Write(localize_request(id_, 1)));
  v1::PoseEstimate estimate;
  ASSERT_TRUE(first->Read(&estimate));

  grpc::ClientContext second_context;
  auto second = open(&second_context);
  second->Write(localize_request(id_, 2));
  EXPECT_FALSE(second->Read(&estimate));
  const grpc::Status refused = second->Finish();
  EXPECT_EQ(refused.error_code(), grpc::StatusCode::FAILED_PRECONDITION);
  EXPECT_NE(refused.error_message().find("already has a Localize stream"), std::string::npos);

  // The first stream is unaffected.
  ASSERT_TRUE(first->Write(localize_request("", 3)));
  ASSERT_TRUE(first->Read(&estimate));
  EXPECT_EQ(estimate.sequence(), 3U);
  first->WritesDone();
  EXPECT_TRUE(first->Finish().ok());
}

TEST_F(LocalizeStreamTest, CloseSessionAbortsItsStream) {
  start();
  grpc::ClientContext context;
  auto stream = open(&context);
  ASSERT_TRUE(stream->Write(localize_request(id_, 1)));
  v1::PoseEstimate estimate;
  ASSERT_TRUE(stream->Read(&estimate));
  // The server counts an answer when its write completes, just after the client reads it.
  ASSERT_TRUE(
      testing::eventually([&] { return harness_->get_session(id_).counters().answered() == 1U; }));
  grpc::ClientContext close_context;
  v1::CloseSessionRequest close;
  close.set_id(id_);
  v1::CloseSessionResponse closed;
  ASSERT_TRUE(harness_->sessions().CloseSession(&close_context, close, &closed).ok());
  EXPECT_EQ(closed.session().counters().answered(), 1U);
  EXPECT_FALSE(stream->Read(&estimate));
  EXPECT_EQ(stream->Finish().error_code(), grpc::StatusCode::ABORTED);
  grpc::Status status;
  harness_->get_session(id_, &status);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::NOT_FOUND);
  EXPECT_TRUE(testing::eventually([&] {
    std::lock_guard<std::mutex> lock(log_->mutex);
    return log_->destroyed == 1;
  }));
}

}  // namespace
}  // namespace psoloc
