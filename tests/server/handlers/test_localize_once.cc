// LocalizeOnce (handlers/localize_once.cc): its computations run on the worker pool
// and at most limits.max_concurrent_localize_once are admitted at once.

#include <gtest/gtest.h>

#include <atomic>
#include <future>
#include <memory>
#include <string>
#include <vector>

#include "tests/server/server_test_support.h"

namespace psoloc {
namespace {

using testing::FakeLog;
using testing::Gate;
using testing::ServerHarness;

v1::LocalizeOnceRequest once_request() {
  v1::LocalizeOnceRequest request;
  request.set_map_name("room");
  *request.mutable_first() = testing::simple_scan();
  *request.mutable_second() = testing::simple_scan();
  request.mutable_odometry()->set_dx(0.1);
  return request;
}

grpc::Status localize_once(ServerHarness& h, v1::LocalizeOnceResponse* response = nullptr) {
  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(30));
  v1::LocalizeOnceResponse ignored;
  return h.sessions().LocalizeOnce(&context, once_request(),
                                   response != nullptr ? response : &ignored);
}

// Records whether each localizer was built on the server's worker pool.
struct PoolProbe {
  std::atomic<PsolocServer*> server{nullptr};
  std::atomic<int> on_pool{0};
  std::atomic<int> off_pool{0};
};

ServerOptions gated_options(const std::shared_ptr<Gate>& gate,
                            const std::shared_ptr<PoolProbe>& probe, size_t max_concurrent,
                            int threads) {
  ServerOptions options;
  options.threads = threads;
  options.limits.max_concurrent_localize_once = max_concurrent;
  LocalizerFactory fake = testing::fake_factory(std::make_shared<FakeLog>(), gate);
  options.localizer_factory = [fake, probe](std::shared_ptr<const PreparedMap> map,
                                            const LocalizerConfig& config) {
    PsolocServer* server = probe->server.load();
    ++(server != nullptr && server->on_worker_pool() ? probe->on_pool : probe->off_pool);
    return fake(std::move(map), config);
  };
  return options;
}

TEST(LocalizeOnce, ComputesOnTheWorkerPool) {
  auto probe = std::make_shared<PoolProbe>();
  ServerHarness h(gated_options(nullptr, probe, 4, 2));
  ASSERT_TRUE(h.ok()) << h.error();
  probe->server = &h.server();
  ASSERT_TRUE(h.put_map(testing::room_map("room")).ok());
  v1::LocalizeOnceResponse response;
  const grpc::Status status = localize_once(h, &response);
  ASSERT_TRUE(status.ok()) << status.error_message();
  EXPECT_EQ(response.status(), v1::STATUS_LOCALIZED);
  EXPECT_NEAR(response.second_pose().x(), 0.1, 1e-9);  // the fake dead-reckons
  EXPECT_EQ(probe->on_pool.load(), 1);
  EXPECT_EQ(probe->off_pool.load(), 0);
  EXPECT_FALSE(h.server().on_worker_pool());  // the test thread is not a pool thread
}

TEST(LocalizeOnce, CallsBeyondTheCapGetResourceExhaustedAndSlotsAreReturned) {
  auto gate = std::make_shared<Gate>(0);
  auto probe = std::make_shared<PoolProbe>();
  ServerHarness h(gated_options(gate, probe, 2, 2));
  ASSERT_TRUE(h.ok()) << h.error();
  ASSERT_TRUE(h.put_map(testing::room_map("room")).ok());

  // Two calls computing (both held at the gate) fill the cap.
  auto first = std::async(std::launch::async, [&] { return localize_once(h); });
  auto second = std::async(std::launch::async, [&] { return localize_once(h); });
  ASSERT_TRUE(gate->wait_for_waiters(2));
  const grpc::Status refused = localize_once(h);
  EXPECT_EQ(refused.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED);
  EXPECT_EQ(refused.error_message(),
            "too many concurrent LocalizeOnce calls (limit 2, --max-concurrent-localize-once); "
            "retry later");

  gate->open();
  EXPECT_TRUE(first.get().ok());
  EXPECT_TRUE(second.get().ok());
  // The slots were given back before the answers went out, so these are admitted.
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(localize_once(h).ok()) << i;
}

TEST(LocalizeOnce, QueuedCallsCountAgainstTheCap) {
  // One worker thread and a cap of 2: the first call computes (held at the gate);
  // of two more, one is admitted and waits in the pool's queue holding the second
  // slot, and the other is refused at once.
  auto gate = std::make_shared<Gate>(0);
  auto probe = std::make_shared<PoolProbe>();
  ServerHarness h(gated_options(gate, probe, 2, 1));
  ASSERT_TRUE(h.ok()) << h.error();
  ASSERT_TRUE(h.put_map(testing::room_map("room")).ok());
  auto first = std::async(std::launch::async, [&] { return localize_once(h); });
  ASSERT_TRUE(gate->wait_for_waiters(1));
  std::vector<std::future<grpc::Status>> more;
  for (int i = 0; i < 2; ++i) {
    more.push_back(std::async(std::launch::async, [&] { return localize_once(h); }));
  }
  // Only a refused call can finish while the gate is shut.
  size_t refused = 2;
  ASSERT_TRUE(testing::eventually([&] {
    for (size_t i = 0; i < more.size(); ++i) {
      if (more[i].wait_for(std::chrono::seconds(0)) == std::future_status::ready) refused = i;
    }
    return refused < more.size();
  }));
  EXPECT_EQ(more[refused].get().error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED);
  gate->open();
  EXPECT_TRUE(first.get().ok());
  EXPECT_TRUE(more[1 - refused].get().ok());
  EXPECT_TRUE(localize_once(h).ok());
}

TEST(LocalizeOnce, ZeroCapIsRefusedAtStart) {
  ServerOptions options;
  options.listen = "127.0.0.1:0";
  options.limits.max_concurrent_localize_once = 0;
  PsolocServer server;
  Result<int> port = server.start(options);
  ASSERT_FALSE(port.ok());
  EXPECT_EQ(port.error(), "max_concurrent_localize_once must be >= 1");
}

}  // namespace
}  // namespace psoloc
