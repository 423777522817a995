// Client: the unary map and session calls against a real in-process server.
#include "psoloc/client/client.h"

#include <gtest/gtest.h>

#include <chrono>
#include <future>
#include <thread>

#include "tests/client/client_test_support.h"

namespace psoloc::client {
namespace {

using psoloc::testing::make_client;
using psoloc::testing::room_map;
using psoloc::testing::ServerHarness;

TEST(Client, CreateRejectsBadOptions) {
  ClientOptions options;
  options.address = "";
  EXPECT_EQ(Client::create(options).status().code, StatusCode::kInvalidArgument);
  options.address = "127.0.0.1:1";
  options.call_deadline = std::chrono::milliseconds(0);
  EXPECT_EQ(Client::create(options).status().code, StatusCode::kInvalidArgument);
  options.call_deadline = std::chrono::milliseconds(100);
  options.reconnect.multiplier = 0.0;
  Status s = Client::create(options).status();
  EXPECT_EQ(s.code, StatusCode::kInvalidArgument);
  EXPECT_NE(s.message.find("backoff.multiplier"), std::string::npos) << s.message;
}

TEST(Client, NoServerIsAStatusNotACrash) {
  ClientOptions options;
  options.address = "127.0.0.1:1";  // nothing listens on port 1
  options.call_deadline = std::chrono::milliseconds(500);
  auto client = Client::create(options);
  ASSERT_TRUE(client.ok());
  StatusOr<std::vector<v1::MapInfo>> maps = (*client)->list_maps();
  ASSERT_FALSE(maps.ok());
  EXPECT_TRUE(maps.status().code == StatusCode::kUnavailable ||
              maps.status().code == StatusCode::kDeadlineExceeded)
      << maps.status().to_string();
}

// A script that starts the server in the background and calls it at once (the
// README's network example): the call waits for the server (wait-for-ready) up to
// its deadline instead of failing with UNAVAILABLE.
TEST(Client, CallMadeBeforeTheServerListensWaitsForIt) {
  // A port that was free a moment ago: bind 0, note the port, release it.
  int port = 0;
  {
    PsolocServer probe;
    ServerOptions options;
    options.listen = "127.0.0.1:0";
    Result<int> bound = probe.start(options);
    ASSERT_TRUE(bound.ok()) << bound.error();
    port = *bound;
  }
  const std::string address = "127.0.0.1:" + std::to_string(port);
  std::unique_ptr<Client> client = make_client(address);
  ASSERT_NE(client, nullptr);
  std::promise<StatusOr<std::vector<v1::MapInfo>>> listed;
  std::thread caller([&] { listed.set_value(client->list_maps()); });
  // The call is in flight, and has failed its first connection attempts, before
  // the server exists.
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  PsolocServer server;
  ServerOptions options;
  options.listen = address;
  options.threads = 1;
  Result<int> started = server.start(options);
  ASSERT_TRUE(started.ok()) << started.error();
  caller.join();
  StatusOr<std::vector<v1::MapInfo>> maps = listed.get_future().get();
  EXPECT_TRUE(maps.ok()) << maps.status().to_string();
}

TEST(Client, DeadlineWithNoServerNamesTheAddress) {
  ClientOptions options;
  options.address = "127.0.0.1:1";  // nothing listens on port 1
  options.call_deadline = std::chrono::milliseconds(300);
  auto client = Client::create(options);
  ASSERT_TRUE(client.ok());
  const auto start = std::chrono::steady_clock::now();
  Status s = (*client)->delete_map("x");
  const double waited_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(s.code, StatusCode::kDeadlineExceeded) << s.to_string();
  EXPECT_NE(s.message.find("127.0.0.1:1"), std::string::npos) << s.message;
  EXPECT_NE(s.message.find("300 ms"), std::string::npos) << s.message;
  EXPECT_GE(waited_s, 0.25);  // it waited for the server, it did not fail at once
}

TEST(Client, MapPutGetListDelete) {
  ServerHarness harness;
  ASSERT_TRUE(harness.ok()) << harness.error();
  auto client = make_client(harness.server().address());
  ASSERT_NE(client, nullptr);

  StatusOr<v1::PutMapResponse> put = client->put_map(room_map("lab"));
  ASSERT_TRUE(put.ok()) << put.status().to_string();
  EXPECT_FALSE(put->replaced());
  EXPECT_EQ(put->info().kind(), "walls");
  EXPECT_TRUE(client->put_map(room_map("lab"))->replaced());

  StatusOr<v1::Map> got = client->get_map("lab");
  ASSERT_TRUE(got.ok()) << got.status().to_string();
  ASSERT_TRUE(got->has_walls());
  EXPECT_EQ(got->walls().polygons(0).corners_size(), 4);

  StatusOr<std::vector<v1::MapInfo>> maps = client->list_maps();
  ASSERT_TRUE(maps.ok());
  ASSERT_EQ(maps->size(), 1U);
  EXPECT_EQ((*maps)[0].name(), "lab");

  EXPECT_TRUE(client->delete_map("lab").ok());
  EXPECT_EQ(client->get_map("lab").status().code, StatusCode::kNotFound);
  EXPECT_EQ(client->delete_map("lab").code, StatusCode::kNotFound);
}

TEST(Client, BadMapIsInvalidArgumentNamingTheField) {
  ServerHarness harness;
  ASSERT_TRUE(harness.ok()) << harness.error();
  auto client = make_client(harness.server().address());
  v1::Map map = room_map("bad");
  map.mutable_walls()->mutable_polygons(0)->mutable_corners()->DeleteSubrange(1, 2);
  Status s = client->put_map(map).status();
  EXPECT_EQ(s.code, StatusCode::kInvalidArgument);
  EXPECT_NE(s.message.find("map.walls.polygons[0]"), std::string::npos) << s.message;
  EXPECT_EQ(client->put_map(room_map("../etc")).status().code, StatusCode::kInvalidArgument);
}

TEST(Client, SessionCreateGetListClose) {
  ServerHarness harness;
  ASSERT_TRUE(harness.ok()) << harness.error();
  auto client = make_client(harness.server().address());
  ASSERT_TRUE(client->put_map(room_map("lab")).ok());

  EXPECT_EQ(client->create_session("nope").status().code, StatusCode::kNotFound);
  StatusOr<v1::SessionInfo> created = client->create_session("lab");
  ASSERT_TRUE(created.ok()) << created.status().to_string();
  EXPECT_FALSE(created->id().empty());
  EXPECT_EQ(created->map_name(), "lab");

  StatusOr<v1::SessionInfo> got = client->get_session(created->id());
  ASSERT_TRUE(got.ok());
  EXPECT_EQ(got->counters().scans(), 0U);
  StatusOr<std::vector<v1::SessionInfo>> sessions = client->list_sessions();
  ASSERT_TRUE(sessions.ok());
  ASSERT_EQ(sessions->size(), 1U);

  EXPECT_TRUE(client->close_session(created->id()).ok());
  EXPECT_EQ(client->get_session(created->id()).status().code, StatusCode::kNotFound);
  EXPECT_EQ(client->close_session(created->id()).status().code, StatusCode::kNotFound);
}

// The SDK's SessionConfig travels as preset + overrides; the server validates them.
TEST(Client, SessionConfigOverridesAreAppliedOrRefusedNamingTheKey) {
  ServerHarness harness;
  ASSERT_TRUE(harness.ok()) << harness.error();
  auto client = make_client(harness.server().address());
  ASSERT_TRUE(client->put_map(room_map("lab")).ok());

  SessionConfig config("paper");
  config.integer("optimizer.pso.population", 40)
      .number("alm.max_rotation_error_deg", 10.0)
      .integer("alm.max_repeats", 0)
      .seed(0);
  StatusOr<v1::SessionInfo> created = client->create_session("lab", config);
  ASSERT_TRUE(created.ok()) << created.status().to_string();
  // The session echoes its effective config: the paper preset and the three overrides.
  EXPECT_EQ(created->config().preset(), "paper");
  EXPECT_EQ(created->config().overrides_size(), 3);
  EXPECT_EQ(created->config().seed(), 0U);

  StatusOr<v1::SessionInfo> typo =
      client->create_session("lab", SessionConfig().integer("optimizer.pso.populaton", 40));
  EXPECT_EQ(typo.status().code, StatusCode::kInvalidArgument);
  EXPECT_NE(typo.status().message.find("unknown key 'optimizer.pso.populaton'"), std::string::npos)
      << typo.status().message;
  StatusOr<v1::SessionInfo> range =
      client->create_session("lab", SessionConfig().number("alm.max_translation_error_m", -1.0));
  EXPECT_EQ(range.status().code, StatusCode::kInvalidArgument);
  EXPECT_NE(range.status().message.find("alm.max_translation_error_m is -1"), std::string::npos)
      << range.status().message;
}

TEST(Client, BearerTokenIsSentOnEveryCall) {
  ServerOptions options;
  options.token = "s3cret-token";
  ServerHarness harness(options);
  ASSERT_TRUE(harness.ok()) << harness.error();

  auto anonymous = make_client(harness.server().address());
  EXPECT_EQ(anonymous->list_maps().status().code, StatusCode::kUnauthenticated);
  auto wrong = make_client(harness.server().address(), "guess");
  EXPECT_EQ(wrong->list_maps().status().code, StatusCode::kUnauthenticated);

  auto authorized = make_client(harness.server().address(), "s3cret-token");
  ASSERT_TRUE(authorized->put_map(room_map("lab")).ok());
  StatusOr<v1::SessionInfo> session = authorized->create_session("lab");
  ASSERT_TRUE(session.ok()) << session.status().to_string();

  // The stream (and the session lookup before it) carry the token as well.
  auto stream = authorized->attach_session(session->id(), psoloc::testing::fast_backoff_options());
  ASSERT_TRUE(stream.ok());
  ASSERT_TRUE((*stream)->send(psoloc::testing::sdk_scan(1.0), OdometryDelta{}).ok());
  StatusOr<PoseEstimate> estimate = (*stream)->next_pose(std::chrono::seconds(30));
  ASSERT_TRUE(estimate.ok()) << estimate.status().to_string();
  EXPECT_EQ(estimate->sequence, 1U);

  // Without the token the stream fails for good (not retried).
  auto denied = anonymous->attach_session(session->id(), psoloc::testing::fast_backoff_options());
  ASSERT_TRUE(denied.ok());
  StatusOr<PoseEstimate> none = (*denied)->next_pose(std::chrono::seconds(30));
  EXPECT_EQ(none.status().code, StatusCode::kUnauthenticated) << none.status().to_string();
  EXPECT_EQ((*denied)->state(), SessionState::kFailed);
  EXPECT_EQ((*denied)->send(psoloc::testing::sdk_scan(2.0), OdometryDelta{}).status().code,
            StatusCode::kUnauthenticated);
}

}  // namespace
}  // namespace psoloc::client
