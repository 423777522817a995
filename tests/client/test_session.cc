// Session: streaming, callbacks, timeouts, bad input and reconnects against a real
// in-process server whose localizer dead-reckons (FakeLocalizer), so the final pose
// is exactly the composition of every odometry delta the server received.
#include "psoloc/client/session.h"

#include <gtest/gtest.h>

#include <cmath>
#include <mutex>
#include <vector>

#include "core/sim/lidar_layout.h"
#include "core/sim/lidar_simulator.h"
#include "psoloc/client/se2.h"
#include "tests/client/client_test_support.h"
#include "tests/support/building_maps.h"

namespace psoloc::client {
namespace {

using psoloc::testing::eventually;
using psoloc::testing::fake_factory;
using psoloc::testing::FakeLog;
using psoloc::testing::make_client;
using psoloc::testing::sdk_room_map;
using psoloc::testing::sdk_scan;
using std::chrono::milliseconds;
using std::chrono::seconds;

// Records state changes from the session's manager thread.
struct StateLog {
  std::mutex mutex;
  std::vector<SessionState> states;
  std::vector<Status> reasons;
  bool saw(SessionState s) {
    std::lock_guard lock(mutex);
    for (SessionState x : states) {
      if (x == s) return true;
    }
    return false;
  }
};

class SessionTest : public ::testing::Test {
 protected:
  void SetUp() override { start_server(); }

  void start_server(const std::string& listen = "127.0.0.1:0") {
    ServerOptions options;
    options.listen = listen;
    options.threads = 2;
    options.localizer_factory = fake_factory(fake_log_);
    server_ = std::make_unique<PsolocServer>();
    Result<int> port = server_->start(options);
    ASSERT_TRUE(port.ok()) << port.error();
    address_ = server_->address();
    if (client_ == nullptr) client_ = make_client(address_);
    ASSERT_TRUE(client_->put_map(sdk_room_map("lab")).ok());
  }

  std::unique_ptr<Session> start(SessionOptions options = psoloc::testing::fast_backoff_options()) {
    options.on_state = [this](SessionState s, const Status& why) {
      std::lock_guard lock(states_.mutex);
      states_.states.push_back(s);
      states_.reasons.push_back(why);
    };
    StatusOr<std::unique_ptr<Session>> session =
        client_->start_session("lab", SessionConfig(), std::move(options));
    EXPECT_TRUE(session.ok()) << session.status().to_string();
    return session.ok() ? std::move(*session) : nullptr;
  }

  std::shared_ptr<FakeLog> fake_log_ = std::make_shared<FakeLog>();
  std::unique_ptr<PsolocServer> server_;
  std::string address_;
  std::unique_ptr<Client> client_;
  StateLog states_;
};

TEST_F(SessionTest, StreamsScansAndDeliversEstimatesToCallbackAndQueue) {
  std::mutex mutex;
  std::vector<uint64_t> seen;
  SessionOptions options = psoloc::testing::fast_backoff_options();
  options.on_pose = [&](const PoseEstimate& e) {
    std::lock_guard lock(mutex);
    seen.push_back(e.sequence);
  };
  std::unique_ptr<Session> session = start(options);
  ASSERT_NE(session, nullptr);

  // Lockstep: each answer before the next scan, so no coalescing anywhere.
  Pose2 expected;
  for (int i = 0; i < 5; ++i) {
    const OdometryDelta delta{i == 0 ? 0.0 : 0.1, 0.0, i == 0 ? 0.0 : 0.05};
    StatusOr<uint64_t> sequence = session->send(sdk_scan(10.0 + i), delta);
    ASSERT_TRUE(sequence.ok()) << sequence.status().to_string();
    EXPECT_EQ(*sequence, static_cast<uint64_t>(i + 1));
    if (i > 0) expected = compose(expected, to_pose(delta));
    StatusOr<PoseEstimate> estimate = session->next_pose(seconds(30));
    ASSERT_TRUE(estimate.ok()) << estimate.status().to_string();
    EXPECT_EQ(estimate->sequence, *sequence);
    EXPECT_DOUBLE_EQ(estimate->timestamp_s, 10.0 + i);
    EXPECT_EQ(estimate->status, LocalizationStatus::kLocalized);
    ASSERT_TRUE(estimate->has_pose);
    EXPECT_NEAR(estimate->pose.x, expected.x, 1e-12);
    EXPECT_NEAR(estimate->pose.y, expected.y, 1e-12);
    EXPECT_NEAR(estimate->pose.theta, expected.theta, 1e-12);
  }
  EXPECT_EQ(session->state(), SessionState::kConnected);
  EXPECT_TRUE(states_.saw(SessionState::kConnected));
  std::lock_guard lock(mutex);
  EXPECT_EQ(seen, (std::vector<uint64_t>{1, 2, 3, 4, 5}));
}

// pose_at's wiring: the SDK composes the odometry it sends and pairs each verified
// estimate with its scan's (the correction's arithmetic: test_map_odom_correction).
// The fake localizer verifies dead reckoning from the origin, so map == SDK odometry.
TEST_F(SessionTest, PoseAtIsTheLastVerifiedPoseExtrapolatedByTheOdometry) {
  std::unique_ptr<Session> session = start();
  ASSERT_NE(session, nullptr);
  EXPECT_FALSE(session->pose_at().has_value()) << "nothing verified yet";
  Pose2 expected;
  for (int i = 0; i < 4; ++i) {
    const OdometryDelta delta{i == 0 ? 0.0 : 0.2, 0.05, i == 0 ? 0.0 : 0.1};
    StatusOr<uint64_t> sequence = session->send(sdk_scan(20.0 + i), delta);
    ASSERT_TRUE(sequence.ok()) << sequence.status().to_string();
    if (i > 0) expected = compose(expected, to_pose(delta));
    ASSERT_TRUE(session->next_pose(seconds(30)).ok());
    const OdometryDelta since{0.3, -0.1, 0.4};  // the controller's motion since send()
    const std::optional<PoseNow> now = session->pose_at(since);
    ASSERT_TRUE(now.has_value());
    const Pose2 want = compose(expected, to_pose(since));
    EXPECT_NEAR(now->pose.x, want.x, 1e-9);
    EXPECT_NEAR(now->pose.y, want.y, 1e-9);
    EXPECT_NEAR(normalize_angle(now->pose.theta - want.theta), 0.0, 1e-9);
    EXPECT_EQ(now->verified_sequence, *sequence);
    EXPECT_DOUBLE_EQ(now->verified_timestamp_s, 20.0 + i);
    EXPECT_DOUBLE_EQ(now->age_s, 0.0);
  }
}

TEST_F(SessionTest, NextPoseTimesOutWithDeadlineExceeded) {
  std::unique_ptr<Session> session = start();
  ASSERT_NE(session, nullptr);
  StatusOr<PoseEstimate> none = session->next_pose(milliseconds(50));
  EXPECT_EQ(none.status().code, StatusCode::kDeadlineExceeded) << none.status().to_string();
  // Still usable afterwards.
  ASSERT_TRUE(session->send(sdk_scan(1.0), OdometryDelta{}).ok());
  EXPECT_TRUE(session->next_pose(seconds(30)).ok());
}

TEST_F(SessionTest, BadScanIsRejectedWithoutHurtingTheSession) {
  std::unique_ptr<Session> session = start();
  ASSERT_NE(session, nullptr);
  Scan empty;
  Status s = session->send(empty, OdometryDelta{}).status();
  EXPECT_EQ(s.code, StatusCode::kInvalidArgument);
  Scan bad = sdk_scan(1.0);
  bad.lasers[0].angle_increment_rad = -0.1;
  s = session->send(bad, OdometryDelta{0.5, 0.0, 0.0}).status();
  EXPECT_EQ(s.code, StatusCode::kInvalidArgument);
  // The server's words (rules/scan_rules.h): the wire's field name.
  EXPECT_NE(s.message.find("scan.lasers[0].angle_increment is -0.1"), std::string::npos)
      << s.message;
  EXPECT_EQ(session->send(sdk_scan(1.0), OdometryDelta{1.0, std::nan(""), 0.0}).status().code,
            StatusCode::kInvalidArgument);
  StatusOr<uint64_t> ok = session->send(sdk_scan(2.0), OdometryDelta{0.25, 0.0, 0.0});
  ASSERT_TRUE(ok.ok());
  EXPECT_EQ(*ok, 1U);  // rejected scans take no sequence number
  EXPECT_TRUE(session->next_pose(seconds(30)).ok());
  // The refused scan's valid motion travelled with the next scan; the NaN one is lost.
  std::lock_guard lock(fake_log_->mutex);
  ASSERT_EQ(fake_log_->deltas.size(), 1U);
  EXPECT_NEAR(fake_log_->deltas[0].x, 0.75, 1e-12);
}

TEST_F(SessionTest, UnknownSessionFailsWithNotFound) {
  StatusOr<std::unique_ptr<Session>> session =
      client_->attach_session("0123456789abcdef0123456789abcdef");
  ASSERT_TRUE(session.ok());
  StatusOr<PoseEstimate> none = (*session)->next_pose(seconds(30));
  EXPECT_EQ(none.status().code, StatusCode::kNotFound) << none.status().to_string();
  EXPECT_EQ((*session)->state(), SessionState::kFailed);
  EXPECT_EQ((*session)->failure().code, StatusCode::kNotFound);
}

TEST_F(SessionTest, ReconnectsAfterABrokenStreamAndLosesNoMotion) {
  std::unique_ptr<Session> session = start();
  ASSERT_NE(session, nullptr);
  Pose2 expected;  // FakeLocalizer ignores the first delta and composes the rest
  std::vector<OdometryDelta> deltas;
  deltas.reserve(12);
  for (int i = 0; i < 12; ++i) {
    deltas.push_back(OdometryDelta{0.05 + 0.01 * i, 0.02 * std::sin(i), 0.1 * std::cos(i)});
  }
  deltas[0] = OdometryDelta{};
  for (size_t i = 1; i < deltas.size(); ++i) expected = compose(expected, to_pose(deltas[i]));

  for (int i = 0; i < 3; ++i) {
    ASSERT_TRUE(session->send(sdk_scan(i), deltas[static_cast<size_t>(i)]).ok());
    ASSERT_TRUE(session->next_pose(seconds(30)).ok());
  }
  // Break the stream as a network fault would, then keep sending at once: those
  // scans race the reconnect and get coalesced, written into the dead stream and
  // re-queued, or sent on the new stream. Either way their motion must arrive.
  session->break_stream_for_testing();
  for (size_t i = 3; i < deltas.size(); ++i) {
    ASSERT_TRUE(session->send(sdk_scan(static_cast<double>(i)), deltas[i]).ok());
  }
  const Status drained = session->drain(seconds(30));
  ASSERT_TRUE(drained.ok()) << drained.to_string();

  PoseEstimate last;
  for (StatusOr<PoseEstimate> e = session->next_pose(milliseconds(0)); e.ok();
       e = session->next_pose(milliseconds(0))) {
    last = *e;
  }
  EXPECT_EQ(last.sequence, deltas.size());
  EXPECT_NEAR(last.pose.x, expected.x, 1e-9);
  EXPECT_NEAR(last.pose.y, expected.y, 1e-9);
  EXPECT_NEAR(last.pose.theta, expected.theta, 1e-9);

  const SessionStats stats = session->stats();
  EXPECT_GE(stats.reconnects, 1U);
  EXPECT_EQ(session->state(), SessionState::kConnected);
  EXPECT_TRUE(states_.saw(SessionState::kReconnecting));
  // The callback runs on the manager thread just after the state changes.
  EXPECT_TRUE(eventually([&] {
    std::lock_guard lock(states_.mutex);
    return states_.states.size() >= 3 && states_.states.back() == SessionState::kConnected;
  }));
  std::lock_guard lock(states_.mutex);
  // connected -> reconnecting (CANCELLED) -> ... -> connected again.
  ASSERT_GE(states_.states.size(), 3U);
  EXPECT_EQ(states_.states.front(), SessionState::kConnected);
  EXPECT_EQ(states_.states.back(), SessionState::kConnected);
}

TEST_F(SessionTest, ReattachesAfterAServerRestartAndFailsOnceTheSessionIsGone) {
  std::unique_ptr<Session> session = start();
  ASSERT_NE(session, nullptr);
  ASSERT_TRUE(session->send(sdk_scan(1.0), OdometryDelta{}).ok());
  ASSERT_TRUE(session->next_pose(seconds(30)).ok());

  // The server stops (streams end with CANCELLED) and comes back on the same port
  // with no sessions: the SDK retries, re-attaches by id and gets NOT_FOUND.
  const std::string listen = address_;
  server_->shutdown();
  ASSERT_TRUE(eventually([&] { return states_.saw(SessionState::kReconnecting); }));
  start_server(listen);
  StatusOr<PoseEstimate> none = session->next_pose(seconds(30));
  EXPECT_EQ(none.status().code, StatusCode::kNotFound) << none.status().to_string();
  EXPECT_EQ(session->state(), SessionState::kFailed);
  EXPECT_EQ(session->send(sdk_scan(2.0), OdometryDelta{}).status().code, StatusCode::kNotFound);
  // The callback runs on the manager thread just after the state changes.
  EXPECT_TRUE(eventually([&] {
    std::lock_guard lock(states_.mutex);
    return !states_.states.empty() && states_.states.back() == SessionState::kFailed;
  }));
  std::lock_guard lock(states_.mutex);
  EXPECT_EQ(states_.reasons.back().code, StatusCode::kNotFound);
}

TEST_F(SessionTest, GivesUpAfterTheBoundedNumberOfAttempts) {
  SessionOptions options = psoloc::testing::fast_backoff_options();
  options.backoff.initial_delay = milliseconds(5);
  options.backoff.max_delay = milliseconds(20);
  options.backoff.max_attempts = 3;
  std::unique_ptr<Session> session = start(options);
  ASSERT_NE(session, nullptr);
  ASSERT_TRUE(session->send(sdk_scan(1.0), OdometryDelta{}).ok());
  ASSERT_TRUE(session->next_pose(seconds(30)).ok());
  server_->shutdown();  // and never back

  StatusOr<PoseEstimate> none = session->next_pose(seconds(60));
  EXPECT_EQ(none.status().code, StatusCode::kUnavailable) << none.status().to_string();
  EXPECT_NE(none.status().message.find("gave up after 3 reconnect attempts"), std::string::npos)
      << none.status().message;
  EXPECT_EQ(session->state(), SessionState::kFailed);
}

TEST_F(SessionTest, DestructorStopsCleanlyWhileReconnecting) {
  SessionOptions options = psoloc::testing::fast_backoff_options();
  options.backoff.initial_delay = std::chrono::seconds(60);  // a long wait to interrupt
  options.backoff.max_delay = std::chrono::seconds(60);
  std::unique_ptr<Session> session = start(options);
  ASSERT_NE(session, nullptr);
  ASSERT_TRUE(session->send(sdk_scan(1.0), OdometryDelta{}).ok());
  ASSERT_TRUE(session->next_pose(seconds(30)).ok());
  session->break_stream_for_testing();
  ASSERT_TRUE(eventually([&] { return session->state() == SessionState::kReconnecting; }));
  // While waiting out the backoff, send() only queues (coalescing) and returns.
  ASSERT_TRUE(session->send(sdk_scan(2.0), OdometryDelta{0.1, 0.0, 0.0}).ok());
  ASSERT_TRUE(session->send(sdk_scan(3.0), OdometryDelta{0.1, 0.0, 0.0}).ok());
  EXPECT_EQ(session->stats().coalesced, 1U);
  session.reset();  // must not wait out the 60 s backoff (ctest would time out)
  EXPECT_TRUE(states_.saw(SessionState::kClosed));
}

// The multi-room building of the core tests, as the SDK sends it.
Map sdk_building_map(const std::string& name) {
  WallMap walls;
  for (const psoloc::Polygon& polygon : psoloc::testing::multi_room_building().polygons) {
    std::vector<Point2>& corners = walls.polygons.emplace_back();
    for (const Eigen::Vector2d& c : polygon) corners.push_back({c.x(), c.y()});
  }
  for (const psoloc::Segment& s : psoloc::testing::multi_room_building().segments) {
    walls.segments.push_back({{s.a.x(), s.a.y()}, {s.b.x(), s.b.y()}});
  }
  return {name, walls};
}

// A FLASER-like scan of the building from `pose`, as the SDK takes it.
Scan simulated_scan(const Pose2& pose, double timestamp_s) {
  static const psoloc::RayWorld world =
      psoloc::RayWorld::from_walls(psoloc::testing::multi_room_building());
  const psoloc::Scan core = psoloc::simulate_scan(world, psoloc::Pose2(pose.x, pose.y, pose.theta),
                                                  psoloc::flaser180_lidar_layout(), timestamp_s);
  Scan scan;
  scan.timestamp_s = core.timestamp_s;
  for (const psoloc::Laser& l : core.lasers) {
    scan.lasers.push_back({{l.mount.x, l.mount.y, l.mount.theta},
                           l.angle_min_rad,
                           l.angle_increment_rad,
                           l.range_min_m,
                           l.range_max_m,
                           l.ranges_m});
  }
  return scan;
}

// Set pose over the wire, with the server's real default localizer: a robot at rest
// is never verified (one view, however many scans); after a right hint and a turn in
// place the scans confirm it, and only then does pose_at() have a pose. Relocalize
// forgets it.
TEST(SessionPoseHint, ARightHintIsConfirmedByTheScansAndRelocalizeForgetsIt) {
  psoloc::testing::ServerHarness harness;
  ASSERT_TRUE(harness.ok()) << harness.error();
  auto client = make_client(harness.server().address());
  ASSERT_TRUE(client->put_map(sdk_building_map("building")).ok());
  StatusOr<std::unique_ptr<Session>> session = client->start_session(
      "building", SessionConfig().seed(1), psoloc::testing::fast_backoff_options());
  ASSERT_TRUE(session.ok()) << session.status().to_string();
  Pose2 truth{14.0, 4.0, 1.0};
  double t = 0.0;
  // Runs n scans turning in place by turn_rad each (0: at rest); returns how many
  // were LOCALIZED and checks each is right.
  const auto turn = [&](int n, double turn_rad) {
    int localized = 0;
    for (int i = 0; i < n; ++i) {
      t += 0.16;
      truth.theta += turn_rad;
      EXPECT_TRUE(
          (*session)->send(simulated_scan(truth, t), OdometryDelta{0.0, 0.0, turn_rad}).ok());
      StatusOr<PoseEstimate> e = (*session)->next_pose(seconds(60));
      EXPECT_TRUE(e.ok()) << e.status().to_string();
      if (!e.ok() || e->status != LocalizationStatus::kLocalized) continue;
      ++localized;
      EXPECT_LT(std::hypot(e->pose.x - truth.x, e->pose.y - truth.y), 0.05);
    }
    return localized;
  };
  const auto stand = [&](int n) { return turn(n, 0.0); };
  EXPECT_EQ(stand(10), 0);
  EXPECT_FALSE((*session)->pose_at().has_value());

  const PoseCovariance rviz{0.25, 0, 0, 0, 0.25, 0, 0, 0, 0.0685};
  ASSERT_TRUE((*session)->set_pose_hint({14.2, 4.2, 1.1}, rviz).ok());
  EXPECT_GT(turn(20, 0.05), 0) << "the hint was never confirmed";
  std::optional<PoseNow> now = (*session)->pose_at();
  ASSERT_TRUE(now.has_value());
  EXPECT_LT(std::hypot(now->pose.x - truth.x, now->pose.y - truth.y), 0.05);

  ASSERT_TRUE((*session)->relocalize().ok());
  EXPECT_FALSE((*session)->pose_at().has_value());
  EXPECT_EQ(stand(8), 0);  // at rest, a whole-map search cannot verify
}

}  // namespace
}  // namespace psoloc::client
