#include "server/session/session_manager.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <string_view>
#include <thread>

#include <spdlog/sinks/sink.h>
#include <spdlog/spdlog.h>
#include <boost/asio/thread_pool.hpp>

#include "server/session/session_id.h"
#include "tests/server/server_test_support.h"
#include "tests/server/session/session_test_sink.h"

namespace psoloc {
namespace {

using testing::FakeLocalizer;
using testing::FakeLog;

class SessionManagerTest : public ::testing::Test {
 protected:
  std::shared_ptr<Session> create(SessionManager& manager, const std::string& map) {
    if (!manager.reserve(map).ok()) return nullptr;
    return manager.commit(map, default_preset(), std::make_unique<FakeLocalizer>(log_, nullptr));
  }
  int destroyed() {
    std::lock_guard<std::mutex> lock(log_->mutex);
    return log_->destroyed;
  }
  boost::asio::thread_pool pool_{2};
  std::shared_ptr<FakeLog> log_ = std::make_shared<FakeLog>();
};

TEST_F(SessionManagerTest, CapsOpenSessionsAndTracksMapUse) {
  SessionManager manager(pool_.get_executor(), {2, 0.0, nullptr});
  auto a = create(manager, "room");
  ASSERT_NE(a, nullptr);
  ASSERT_TRUE(manager.reserve("grid").ok());  // reserved slots count too
  grpc::Status third = manager.reserve("room");
  EXPECT_EQ(third.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED);
  EXPECT_TRUE(manager.map_in_use("grid"));
  manager.cancel("grid");
  EXPECT_FALSE(manager.map_in_use("grid"));
  EXPECT_TRUE(manager.map_in_use("room"));
  EXPECT_TRUE(validate_session_id(a->id()).ok());
  EXPECT_EQ(manager.get(a->id()), a);
  EXPECT_EQ(manager.list().size(), 1U);
  EXPECT_EQ(manager.close(a->id(), grpc::Status::CANCELLED), a);
  EXPECT_FALSE(manager.map_in_use("room"));
  EXPECT_EQ(manager.get(a->id()), nullptr);
  EXPECT_EQ(manager.close(a->id(), grpc::Status::CANCELLED), nullptr);
  manager.stop(grpc::Status::CANCELLED);
  pool_.join();
  EXPECT_EQ(destroyed(), 1);
}

TEST_F(SessionManagerTest, IdleSessionsExpireAndReleaseEverything) {
  SessionManager manager(pool_.get_executor(), {8, 0.05, nullptr});
  auto session = create(manager, "room");
  ASSERT_NE(session, nullptr);
  const std::string id = session->id();
  session.reset();
  manager.start_expiry();
  EXPECT_TRUE(testing::eventually([&] { return manager.get(id) == nullptr; }));
  EXPECT_FALSE(manager.map_in_use("room"));
  EXPECT_TRUE(testing::eventually([&] { return destroyed() == 1; }));
  manager.stop(grpc::Status::CANCELLED);
}

TEST_F(SessionManagerTest, AttachedSessionsDoNotExpire) {
  SessionManager manager(pool_.get_executor(), {8, 0.01, nullptr});
  auto attached = create(manager, "room");
  auto idle = create(manager, "room");
  auto sink = std::make_shared<testing::RecordingSink>();
  ASSERT_TRUE(attached->attach(sink).ok());
  // Wait until the idle one is past the timeout (what we wait for, not a timing check).
  ASSERT_TRUE(testing::eventually([&] { return idle->idle_seconds() > 0.02; }));
  EXPECT_EQ(manager.expire_idle(), 1U);
  EXPECT_NE(manager.get(attached->id()), nullptr);
  EXPECT_EQ(manager.get(idle->id()), nullptr);
  manager.stop(grpc::Status(grpc::StatusCode::CANCELLED, "stopping"));
  ASSERT_TRUE(sink->finished().has_value());
  EXPECT_EQ(sink->finished()->error_code(), grpc::StatusCode::CANCELLED);
  EXPECT_EQ(manager.reserve("room").error_code(), grpc::StatusCode::UNAVAILABLE);
}

// Holds a sweep inside expire_idle(): the log line it writes for an expired session
// waits here until released, so the test can act while the sweep runs. Other lines
// pass (and are dropped) at once: no lock is shared with them.
class ExpiryLogGate : public spdlog::sinks::sink {
 public:
  bool wait_until_entered() {
    std::unique_lock<std::mutex> lock(gate_mutex_);
    return changed_.wait_for(lock, std::chrono::seconds(20), [&] { return entered_; });
  }
  void release() {
    std::lock_guard<std::mutex> lock(gate_mutex_);
    released_ = true;
    changed_.notify_all();
  }
  void log(const spdlog::details::log_msg& message) override {
    const std::string_view text(message.payload.data(), message.payload.size());
    if (text.find("event=expire") == std::string_view::npos) return;
    std::unique_lock<std::mutex> lock(gate_mutex_);
    entered_ = true;
    changed_.notify_all();
    changed_.wait(lock, [&] { return released_; });
  }
  void flush() override {}
  void set_pattern(const std::string& /*pattern*/) override {}
  void set_formatter(std::unique_ptr<spdlog::formatter> /*formatter*/) override {}

 private:
  std::mutex gate_mutex_;
  std::condition_variable changed_;
  bool entered_ = false;
  bool released_ = false;
};

// The sweep runs on a pool thread: a manager destroyed while one runs must wait for
// it. Before, it returned at once and the sweep went on in freed memory (a test's
// manager on the stack): the likeliest cause of the TSan stage's hang in this binary
// in CI (stop 26), right after IdleSessionsExpireAndReleaseEverything.
TEST_F(SessionManagerTest, DestroyingTheManagerWaitsForTheSweepInProgress) {
  auto gate = std::make_shared<ExpiryLogGate>();
  const auto previous_logger = spdlog::default_logger();
  spdlog::set_default_logger(std::make_shared<spdlog::logger>("expiry-gate", gate));
  struct Restore {
    std::shared_ptr<ExpiryLogGate> gate;
    std::shared_ptr<spdlog::logger> logger;
    ~Restore() {
      gate->release();
      spdlog::set_default_logger(logger);
    }
  } restore{gate, previous_logger};

  auto manager = std::make_unique<SessionManager>(pool_.get_executor(),
                                                  SessionManagerOptions{8, 0.01, nullptr});
  ASSERT_NE(create(*manager, "room"), nullptr);  // idle from the start
  manager->start_expiry();
  ASSERT_TRUE(gate->wait_until_entered());
  std::atomic<bool> destroyed{false};
  std::thread destroyer([&] {
    manager.reset();
    destroyed = true;
  });
  // Ample time for a destructor that does not wait to return (not a timing check:
  // one that waits cannot return before the release below, however long this is).
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_FALSE(destroyed.load());
  gate->release();
  destroyer.join();
  EXPECT_TRUE(destroyed.load());
}

TEST(SessionId, RandomAndValidated) {
  const std::string a = make_session_id();
  EXPECT_NE(a, make_session_id());
  EXPECT_TRUE(validate_session_id(a).ok());
  EXPECT_FALSE(validate_session_id("").ok());
  EXPECT_FALSE(validate_session_id(a.substr(1)).ok());
  EXPECT_FALSE(validate_session_id("ABCDEF0123456789ABCDEF0123456789").ok());
  EXPECT_EQ(validate_session_id("../etc").error(),
            "session id '../etc' is malformed: expected 32 lowercase hex digits");
}

}  // namespace
}  // namespace psoloc
