// Client: the unary map and session calls against a real in-process server.
#include "psoloc/client/client.h"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <future>
#include <thread>
#include <variant>

#include "tests/client/client_test_support.h"

namespace psoloc::client {
namespace {

using psoloc::testing::make_client;
using psoloc::testing::make_temp_dir;
using psoloc::testing::sdk_room_map;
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
  StatusOr<std::vector<MapInfo>> maps = (*client)->list_maps();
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
  std::promise<StatusOr<std::vector<MapInfo>>> listed;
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
  StatusOr<std::vector<MapInfo>> maps = listed.get_future().get();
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

  StatusOr<PutMapResult> put = client->put_map(sdk_room_map("lab"));
  ASSERT_TRUE(put.ok()) << put.status().to_string();
  EXPECT_FALSE(put->replaced);
  EXPECT_EQ(put->info.kind, "walls");
  EXPECT_EQ(put->info.walls, 4U);
  EXPECT_TRUE(client->put_map(sdk_room_map("lab"))->replaced);

  StatusOr<Map> got = client->get_map("lab");
  ASSERT_TRUE(got.ok()) << got.status().to_string();
  EXPECT_EQ(got->name, "lab");
  const auto* walls = std::get_if<WallMap>(&got->content);
  ASSERT_NE(walls, nullptr);
  ASSERT_EQ(walls->polygons.size(), 1U);
  ASSERT_EQ(walls->polygons[0].size(), 4U);
  EXPECT_EQ(walls->polygons[0][2].x, 4.0);
  EXPECT_EQ(walls->polygons[0][2].y, 3.0);

  StatusOr<std::vector<MapInfo>> maps = client->list_maps();
  ASSERT_TRUE(maps.ok());
  ASSERT_EQ(maps->size(), 1U);
  EXPECT_EQ((*maps)[0].name, "lab");

  EXPECT_TRUE(client->delete_map("lab").ok());
  EXPECT_EQ(client->get_map("lab").status().code, StatusCode::kNotFound);
  EXPECT_EQ(client->delete_map("lab").code, StatusCode::kNotFound);
}

TEST(Client, BadMapIsInvalidArgumentNamingTheField) {
  ServerHarness harness;
  ASSERT_TRUE(harness.ok()) << harness.error();
  auto client = make_client(harness.server().address());
  Map map = sdk_room_map("bad");
  std::get<WallMap>(map.content).polygons[0].resize(2);
  Status s = client->put_map(map).status();
  EXPECT_EQ(s.code, StatusCode::kInvalidArgument);
  EXPECT_NE(s.message.find("map.walls.polygons[0]"), std::string::npos) << s.message;
  EXPECT_EQ(client->put_map(sdk_room_map("../etc")).status().code, StatusCode::kInvalidArgument);
}

TEST(Client, SessionCreateGetListClose) {
  ServerHarness harness;
  ASSERT_TRUE(harness.ok()) << harness.error();
  auto client = make_client(harness.server().address());
  ASSERT_TRUE(client->put_map(sdk_room_map("lab")).ok());

  EXPECT_EQ(client->create_session("nope").status().code, StatusCode::kNotFound);
  StatusOr<SessionInfo> created = client->create_session("lab");
  ASSERT_TRUE(created.ok()) << created.status().to_string();
  EXPECT_FALSE(created->id.empty());
  EXPECT_EQ(created->map_name, "lab");

  StatusOr<SessionInfo> got = client->get_session(created->id);
  ASSERT_TRUE(got.ok());
  EXPECT_EQ(got->counters.scans, 0U);
  EXPECT_EQ(got->state, ServerSessionState::kOpen);
  EXPECT_EQ(got->last_status, LocalizationStatus::kUnspecified);
  EXPECT_FALSE(got->last_pose.has_value());
  StatusOr<std::vector<SessionInfo>> sessions = client->list_sessions();
  ASSERT_TRUE(sessions.ok());
  ASSERT_EQ(sessions->size(), 1U);

  EXPECT_TRUE(client->close_session(created->id).ok());
  EXPECT_EQ(client->get_session(created->id).status().code, StatusCode::kNotFound);
  EXPECT_EQ(client->close_session(created->id).status().code, StatusCode::kNotFound);
}

// The SDK's SessionConfig travels as preset + overrides; the server validates them.
TEST(Client, SessionConfigOverridesAreAppliedOrRefusedNamingTheKey) {
  ServerHarness harness;
  ASSERT_TRUE(harness.ok()) << harness.error();
  auto client = make_client(harness.server().address());
  ASSERT_TRUE(client->put_map(sdk_room_map("lab")).ok());

  SessionConfig config("paper");
  config.integer("optimizer.pso.population", 40)
      .number("alm.max_rotation_error_deg", 10.0)
      .integer("alm.max_repeats", 0)
      .seed(0);
  StatusOr<SessionInfo> created = client->create_session("lab", config);
  ASSERT_TRUE(created.ok()) << created.status().to_string();
  // The session echoes its effective config: the paper preset and the three overrides.
  EXPECT_EQ(created->config.preset(), "paper");
  EXPECT_EQ(created->config.overrides().size(), 3U);
  EXPECT_EQ(created->config.seed(), std::optional<uint64_t>(0));

  StatusOr<SessionInfo> typo =
      client->create_session("lab", SessionConfig().integer("optimizer.pso.populaton", 40));
  EXPECT_EQ(typo.status().code, StatusCode::kInvalidArgument);
  EXPECT_NE(typo.status().message.find("unknown key 'optimizer.pso.populaton'"), std::string::npos)
      << typo.status().message;
  StatusOr<SessionInfo> range =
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
  ASSERT_TRUE(authorized->put_map(sdk_room_map("lab")).ok());
  StatusOr<SessionInfo> session = authorized->create_session("lab");
  ASSERT_TRUE(session.ok()) << session.status().to_string();

  // The stream (and the session lookup before it) carry the token as well.
  auto stream = authorized->attach_session(session->id, psoloc::testing::fast_backoff_options());
  ASSERT_TRUE(stream.ok());
  ASSERT_TRUE((*stream)->send(psoloc::testing::sdk_scan(1.0), OdometryDelta{}).ok());
  StatusOr<PoseEstimate> estimate = (*stream)->next_pose(std::chrono::seconds(30));
  ASSERT_TRUE(estimate.ok()) << estimate.status().to_string();
  EXPECT_EQ(estimate->sequence, 1U);

  // Without the token the stream fails for good (not retried).
  auto denied = anonymous->attach_session(session->id, psoloc::testing::fast_backoff_options());
  ASSERT_TRUE(denied.ok());
  StatusOr<PoseEstimate> none = (*denied)->next_pose(std::chrono::seconds(30));
  EXPECT_EQ(none.status().code, StatusCode::kUnauthenticated) << none.status().to_string();
  EXPECT_EQ((*denied)->state(), SessionState::kFailed);
  EXPECT_EQ((*denied)->send(psoloc::testing::sdk_scan(2.0), OdometryDelta{}).status().code,
            StatusCode::kUnauthenticated);
}

void write_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

// Client::put_map_file: the server parses the files with the CLI's reader.
TEST(Client, PutMapFileSendsAWallMapAndAMapServerGridWithItsImage) {
  ServerHarness harness;
  ASSERT_TRUE(harness.ok()) << harness.error();
  auto client = make_client(harness.server().address());
  const std::filesystem::path dir = make_temp_dir("put-map-file");
  write_file(dir / "room.yaml",
             "type: walls\nunit: cm\npolygons:\n  - [[0, 0], [400, 0], [400, 300], [0, 300]]\n");
  StatusOr<PutMapResult> walls = client->put_map_file("room", (dir / "room.yaml").string());
  ASSERT_TRUE(walls.ok()) << walls.status().to_string();
  EXPECT_EQ(walls->info.kind, "walls");
  EXPECT_EQ(walls->info.walls, 4U);
  StatusOr<Map> room = client->get_map("room");
  ASSERT_TRUE(room.ok());
  EXPECT_DOUBLE_EQ(std::get<WallMap>(room->content).polygons[0][2].x, 4.0);  // cm -> m

  // map_server: a 3 x 2 P2 image beside the YAML; the top image row is the grid's last.
  std::filesystem::create_directories(dir / "maps");
  write_file(dir / "maps" / "lab.pgm", "P2\n3 2\n255\n0 254 254\n254 254 0\n");
  write_file(dir / "maps" / "lab.yaml",
             "image: lab.pgm\nresolution: 0.5\norigin: [1.0, 2.0, 0.0]\nnegate: 0\n"
             "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  StatusOr<PutMapResult> grid = client->put_map_file("lab", (dir / "maps" / "lab.yaml").string());
  ASSERT_TRUE(grid.ok()) << grid.status().to_string();
  EXPECT_EQ(grid->info.kind, "grid");
  EXPECT_EQ(grid->info.width, 3U);
  EXPECT_EQ(grid->info.height, 2U);
  StatusOr<Map> lab = client->get_map("lab");
  ASSERT_TRUE(lab.ok());
  const OccupancyGrid& g = std::get<OccupancyGrid>(lab->content);
  EXPECT_DOUBLE_EQ(g.resolution_m, 0.5);
  EXPECT_DOUBLE_EQ(g.origin.y, 2.0);
  EXPECT_EQ(g.cells, (std::vector<int8_t>{0, 0, 100, 100, 0, 0}));
  std::filesystem::remove_all(dir);
}

TEST(Client, PutMapFileErrorsNameTheFileAndWhatWasExpected) {
  ServerHarness harness;
  ASSERT_TRUE(harness.ok()) << harness.error();
  auto client = make_client(harness.server().address());
  const std::filesystem::path dir = make_temp_dir("put-map-file-bad");
  const std::string missing = (dir / "nope.yaml").string();
  Status s = client->put_map_file("x", missing).status();
  EXPECT_EQ(s.code, StatusCode::kNotFound);
  EXPECT_NE(s.message.find(missing + ": cannot open (expected a wall-map YAML"), std::string::npos)
      << s.message;

  write_file(dir / "notes.yaml", "hello: world\n");
  s = client->put_map_file("x", (dir / "notes.yaml").string()).status();
  EXPECT_EQ(s.code, StatusCode::kInvalidArgument);
  EXPECT_NE(s.message.find("notes.yaml: not a map file: expected a top-level 'image:' key"),
            std::string::npos)
      << s.message;

  write_file(dir / "grid.yaml", "image: gone.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n");
  s = client->put_map_file("x", (dir / "grid.yaml").string()).status();
  EXPECT_EQ(s.code, StatusCode::kNotFound);
  EXPECT_NE(s.message.find("the PGM or PNG image"), std::string::npos) << s.message;
  EXPECT_NE(s.message.find("gone.pgm"), std::string::npos) << s.message;

  write_file(dir / "gone.pgm", "P2\n2 1\n255\n0\n");  // one pixel short
  s = client->put_map_file("x", (dir / "grid.yaml").string()).status();
  EXPECT_EQ(s.code, StatusCode::kInvalidArgument);
  EXPECT_NE(s.message.find("grid.yaml: image: "), std::string::npos) << s.message;

  write_file(dir / "bad.yaml", "image: gone.pgm\nresolution: -1\norigin: [0, 0, 0]\n");
  s = client->put_map_file("x", (dir / "bad.yaml").string()).status();
  EXPECT_EQ(s.code, StatusCode::kInvalidArgument);
  EXPECT_NE(s.message.find("bad.yaml: resolution"), std::string::npos) << s.message;
  EXPECT_TRUE(client->list_maps()->empty());  // nothing stored
  std::filesystem::remove_all(dir);
}

// SessionConfig::yaml: the server reads a config file's text with the CLI's reader.
TEST(Client, SessionConfigYamlIsReadByTheServerOverThePreset) {
  ServerHarness harness;
  ASSERT_TRUE(harness.ok()) << harness.error();
  auto client = make_client(harness.server().address());
  ASSERT_TRUE(client->put_map(sdk_room_map("lab")).ok());
  const std::filesystem::path dir = make_temp_dir("config-yaml");
  write_file(dir / "robot.yaml", "optimizer:\n  pso:\n    population: 33\n");
  StatusOr<SessionConfig> config =
      SessionConfig::from_yaml_file((dir / "robot.yaml").string(), "paper");
  ASSERT_TRUE(config.ok()) << config.status().to_string();
  config->seed(7);
  StatusOr<SessionInfo> created = client->create_session("lab", *config);
  ASSERT_TRUE(created.ok()) << created.status().to_string();
  EXPECT_EQ(created->config.preset(), "paper");
  bool population = false;
  for (const SessionConfig::Override& o : created->config.overrides()) {
    if (o.key == "optimizer.pso.population") population = std::get<int64_t>(o.value) == 33;
  }
  EXPECT_TRUE(population) << "the file's key did not reach the session";
  EXPECT_EQ(created->config.seed(), std::optional<uint64_t>(7));

  write_file(dir / "typo.yaml", "optimizer:\n  pso:\n    populaton: 33\n");
  StatusOr<SessionInfo> typo =
      client->create_session("lab", *SessionConfig::from_yaml_file((dir / "typo.yaml").string()));
  EXPECT_EQ(typo.status().code, StatusCode::kInvalidArgument);
  EXPECT_NE(typo.status().message.find("config.yaml: " + (dir / "typo.yaml").string()),
            std::string::npos)
      << typo.status().message;
  EXPECT_EQ(SessionConfig::from_yaml_file((dir / "none.yaml").string()).status().code,
            StatusCode::kNotFound);
  std::filesystem::remove_all(dir);
}

TEST(Client, PoseHintAndRelocalizeAreRefusedNamingTheField) {
  ServerHarness harness;
  ASSERT_TRUE(harness.ok()) << harness.error();
  auto client = make_client(harness.server().address());
  ASSERT_TRUE(client->put_map(sdk_room_map("lab")).ok());
  StatusOr<SessionInfo> created = client->create_session("lab");
  ASSERT_TRUE(created.ok()) << created.status().to_string();
  const PoseCovariance rviz{0.25, 0, 0, 0, 0.25, 0, 0, 0, 0.0685};
  EXPECT_TRUE(client->set_pose_hint(created->id, {2.0, 1.5, 0.3}, rviz).ok());
  EXPECT_TRUE(client->relocalize(created->id).ok());

  Status s = client->set_pose_hint(created->id, {2.0, 1.5, 0.3}, PoseCovariance{});
  EXPECT_EQ(s.code, StatusCode::kInvalidArgument);
  EXPECT_NE(s.message.find("pose_hint.covariance is not positive definite"), std::string::npos)
      << s.message;
  s = client->set_pose_hint(created->id, {20.0, 1.5, 0.3}, rviz);
  EXPECT_EQ(s.code, StatusCode::kInvalidArgument);
  EXPECT_NE(s.message.find("outside the map's free space"), std::string::npos) << s.message;
  PoseCovariance nan = rviz;
  nan[4] = std::nan("");
  s = client->set_pose_hint(created->id, {2.0, 1.5, 0.3}, nan);
  EXPECT_EQ(s.code, StatusCode::kInvalidArgument);
  EXPECT_NE(s.message.find("covariance[4] is NaN"), std::string::npos) << s.message;
  s = client->set_pose_hint(created->id, {std::nan(""), 1.5, 0.3}, rviz);
  EXPECT_NE(s.message.find("pose.x is NaN"), std::string::npos) << s.message;
  EXPECT_EQ(client->set_pose_hint("0123456789abcdef0123456789abcdef", {2, 1.5, 0}, rviz).code,
            StatusCode::kNotFound);
  EXPECT_EQ(client->relocalize("0123456789abcdef0123456789abcdef").code, StatusCode::kNotFound);

  // A localizer without a hinted search says so.
  StatusOr<SessionInfo> paper = client->create_session("lab", SessionConfig("paper"));
  ASSERT_TRUE(paper.ok());
  s = client->set_pose_hint(paper->id, {2.0, 1.5, 0.3}, rviz);
  EXPECT_EQ(s.code, StatusCode::kInvalidArgument);
  EXPECT_NE(s.message.find("global localizer"), std::string::npos) << s.message;
  EXPECT_TRUE(client->relocalize(paper->id).ok());
}

}  // namespace
}  // namespace psoloc::client
