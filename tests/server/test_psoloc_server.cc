// PsolocServer in-process on port 0, driven through the generated stubs.

#include "server/psoloc_server.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include <grpcpp/generic/generic_stub.h>
#include <fstream>
#include <future>
#include <sstream>
#include <thread>

#include "core/sim/bundled_workspace.h"
#include "core/sim/lidar_layout.h"
#include "core/sim/lidar_simulator.h"
#include "server/auth/token_auth.h"
#include "tests/server/health_check.h"
#include "tests/server/server_test_support.h"
#include "tests/support/pose_matchers.h"
#include "wire/config_convert.h"
#include "wire/map_convert.h"
#include "wire/pose_convert.h"
#include "wire/scan_convert.h"

namespace psoloc {
namespace {

namespace fs = std::filesystem;
using testing::FakeLog;
using testing::Gate;
using testing::localize_request;
using testing::room_map;
using testing::ServerHarness;

grpc::Status localize_once_status(ServerHarness& h, const v1::LocalizeOnceRequest& request,
                                  v1::LocalizeOnceResponse* response = nullptr) {
  grpc::ClientContext context;
  v1::LocalizeOnceResponse ignored;
  return h.sessions().LocalizeOnce(&context, request, response ? response : &ignored);
}

// The first message of a Localize stream and the status the server ends it with.
grpc::Status stream_status(ServerHarness& h, const v1::LocalizeRequest& request) {
  grpc::ClientContext context;
  auto stream = h.sessions().Localize(&context);
  stream->Write(request);
  v1::PoseEstimate estimate;
  while (stream->Read(&estimate)) {
  }
  return stream->Finish();
}

TEST(PsolocServer, BadInputsGetPreciseCodesAndTheServerKeepsServing) {
  auto log = std::make_shared<FakeLog>();
  ServerOptions options;
  options.localizer_factory = testing::fake_factory(log);
  options.limits.max_map_cells = 1000;
  options.limits.max_map_segments = 100;
  options.limits.max_beams_per_scan = 64;
  options.limits.max_population = 500;
  options.limits.max_message_bytes = 1 << 20;
  ServerHarness h(options);
  ASSERT_TRUE(h.ok()) << h.error();
  ASSERT_TRUE(h.put_map(room_map("room")).ok());
  const std::string id = h.create_session("room");
  ASSERT_FALSE(id.empty());
  const std::string unknown_id(32, 'a');

  struct Case {
    const char* label;
    std::function<grpc::Status()> call;
    grpc::StatusCode code;
    std::string message;  // a substring of the status message
  };
  const std::vector<Case> cases = {
      {"path name", [&] { return h.put_map(room_map("../x")); }, grpc::StatusCode::INVALID_ARGUMENT,
       "map name '../x' has '/' at position 2"},
      {"negative resolution",
       [&] {
         v1::Map m = testing::grid_map();
         m.mutable_grid()->set_resolution(-0.05);
         return h.put_map(m);
       },
       grpc::StatusCode::INVALID_ARGUMENT, "map.grid.resolution is -0.05, must be > 0"},
      {"cells size",
       [&] {
         v1::Map m = testing::grid_map();
         m.mutable_grid()->set_cells(std::string(10, '\0'));
         return h.put_map(m);
       },
       grpc::StatusCode::INVALID_ARGUMENT,
       "map.grid.cells has 10 bytes, expected width x height = 12"},
      {"2-corner polygon",
       [&] {
         v1::Map m = room_map("r2");
         m.mutable_walls()->mutable_polygons(0)->mutable_corners()->DeleteSubrange(2, 2);
         return h.put_map(m);
       },
       grpc::StatusCode::INVALID_ARGUMENT, "map.walls.polygons[0] has 2 corners, must be >= 3"},
      {"too many cells",
       [&] {
         v1::Map m = testing::grid_map("big");
         m.mutable_grid()->set_width(100);
         m.mutable_grid()->set_height(100);
         m.mutable_grid()->set_cells(std::string(10000, '\0'));
         return h.put_map(m);
       },
       grpc::StatusCode::RESOURCE_EXHAUSTED, "map.grid has 10000 cells, the server allows 1000"},
      {"too many walls",
       [&] {
         v1::Map m = room_map("many");
         v1::Polygon* p = m.mutable_walls()->add_polygons();
         for (int i = 0; i < 200; ++i) {
           p->add_corners()->set_x(std::cos(i * 0.0314));
           p->mutable_corners(i)->set_y(std::sin(i * 0.0314));
         }
         return h.put_map(m);
       },
       grpc::StatusCode::RESOURCE_EXHAUSTED, "map.walls has 204 walls, the server allows 100"},
      {"message too large",
       [&] {
         v1::Map m = testing::grid_map("huge");
         m.mutable_grid()->set_cells(std::string(2 << 20, '\0'));
         return h.put_map(m);
       },
       grpc::StatusCode::RESOURCE_EXHAUSTED, ""},
      {"unknown map get",
       [&] {
         grpc::ClientContext c;
         v1::GetMapRequest r;
         r.set_name("nope");
         v1::GetMapResponse out;
         return h.maps().GetMap(&c, r, &out);
       },
       grpc::StatusCode::NOT_FOUND, "no map named 'nope'"},
      {"unknown map delete",
       [&] {
         grpc::ClientContext c;
         v1::DeleteMapRequest r;
         r.set_name("nope");
         v1::DeleteMapResponse out;
         return h.maps().DeleteMap(&c, r, &out);
       },
       grpc::StatusCode::NOT_FOUND, "no map named 'nope'"},
      {"session on unknown map",
       [&] {
         grpc::Status s;
         h.create_session("nope", &s);
         return s;
       },
       grpc::StatusCode::NOT_FOUND, "no map named 'nope'"},
      {"bad preset",
       [&] {
         grpc::Status s;
         v1::SessionConfig config;
         config.set_preset("fast");
         h.create_session("room", &s, config);
         return s;
       },
       grpc::StatusCode::INVALID_ARGUMENT, "config.preset: unknown preset 'fast'"},
      {"population over limit",
       [&] {
         grpc::Status s;
         v1::SessionConfig config;
         v1::ConfigOverride* o = config.add_overrides();
         o->set_key("optimizer.pso.population");
         o->set_integer(100000);
         h.create_session("room", &s, config);
         return s;
       },
       grpc::StatusCode::RESOURCE_EXHAUSTED,
       "config: optimizer.pso.population is 100000, the server allows 500"},
      {"per-optimizer population over limit",
       [&] {
         grpc::Status s;
         v1::SessionConfig config;
         v1::ConfigOverride* o = config.add_overrides();
         o->set_key("optimizer.ga.population");
         o->set_integer(100000);
         h.create_session("room", &s, config);
         return s;
       },
       grpc::StatusCode::RESOURCE_EXHAUSTED,
       "config: optimizer.ga.population is 100000, the server allows 500"},
      {"malformed session id",
       [&] {
         grpc::Status s;
         h.get_session("xyz", &s);
         return s;
       },
       grpc::StatusCode::INVALID_ARGUMENT, "session id 'xyz' is malformed"},
      {"unknown session",
       [&] {
         grpc::Status s;
         h.get_session(unknown_id, &s);
         return s;
       },
       grpc::StatusCode::NOT_FOUND, "no session " + unknown_id},
      {"close unknown session",
       [&] {
         grpc::ClientContext c;
         v1::CloseSessionRequest r;
         r.set_id(unknown_id);
         v1::CloseSessionResponse out;
         return h.sessions().CloseSession(&c, r, &out);
       },
       grpc::StatusCode::NOT_FOUND, "no session"},
      {"stream without session id", [&] { return stream_status(h, localize_request("", 1)); },
       grpc::StatusCode::INVALID_ARGUMENT, "the first LocalizeRequest must name the session"},
      {"stream on unknown session",
       [&] { return stream_status(h, localize_request(unknown_id, 1)); },
       grpc::StatusCode::NOT_FOUND, "no session"},
      {"session id changed within the stream",
       [&] {
         grpc::ClientContext context;
         auto stream = h.sessions().Localize(&context);
         stream->Write(localize_request(id, 1));
         stream->Write(localize_request(unknown_id, 2));
         v1::PoseEstimate estimate;
         while (stream->Read(&estimate)) {
         }
         return stream->Finish();
       },
       grpc::StatusCode::INVALID_ARGUMENT, "session_id changed within the stream"},
      {"NaN odometry once",
       [&] {
         v1::LocalizeOnceRequest r;
         r.set_map_name("room");
         *r.mutable_first() = testing::simple_scan();
         *r.mutable_second() = testing::simple_scan();
         r.mutable_odometry()->set_dx(std::nan(""));
         return localize_once_status(h, r);
       },
       grpc::StatusCode::INVALID_ARGUMENT, "odometry.dx is NaN"},
      {"once on unknown map",
       [&] {
         v1::LocalizeOnceRequest r;
         r.set_map_name("nope");
         *r.mutable_first() = testing::simple_scan();
         *r.mutable_second() = testing::simple_scan();
         return localize_once_status(h, r);
       },
       grpc::StatusCode::NOT_FOUND, "no map named 'nope'"},
      {"once with a bad second scan",
       [&] {
         v1::LocalizeOnceRequest r;
         r.set_map_name("room");
         *r.mutable_first() = testing::simple_scan();
         return localize_once_status(h, r);
       },
       grpc::StatusCode::INVALID_ARGUMENT, "second has no lasers"},
  };
  for (const Case& c : cases) {
    const grpc::Status status = c.call();
    EXPECT_EQ(status.error_code(), c.code) << c.label << ": " << status.error_message();
    EXPECT_NE(status.error_message().find(c.message), std::string::npos)
        << c.label << ": got '" << status.error_message() << "', want '" << c.message << "'";
  }

  // Still serving: the session whose stream sent a bad scan takes a good one.
  grpc::ClientContext context;
  auto stream = h.sessions().Localize(&context);
  ASSERT_TRUE(stream->Write(localize_request(id, 7, 0.1)));
  v1::PoseEstimate estimate;
  ASSERT_TRUE(stream->Read(&estimate));
  EXPECT_EQ(estimate.sequence(), 7U);
  EXPECT_EQ(estimate.status(), v1::STATUS_LOCALIZED);
  stream->WritesDone();
  EXPECT_TRUE(stream->Finish().ok());
}

// A bad scan is the robot's problem for one scan, not a protocol error: it is answered
// with STATUS_REJECTED naming the field, the stream goes on, and the rejected scans'
// odometry reaches the localizer with the next good scan.
TEST(PsolocServer, BadScansAreRejectedOneByOneAndTheStreamGoesOn) {
  auto log = std::make_shared<FakeLog>();
  ServerOptions options;
  options.localizer_factory = testing::fake_factory(log);
  options.limits.max_beams_per_scan = 64;
  ServerHarness h(options);
  ASSERT_TRUE(h.ok()) << h.error();
  ASSERT_TRUE(h.put_map(room_map("room")).ok());
  const std::string id = h.create_session("room");
  ASSERT_FALSE(id.empty());

  struct Bad {
    std::function<void(v1::LocalizeRequest&)> mutate;
    std::string rejection;
  };
  const std::vector<Bad> bad = {
      {[](v1::LocalizeRequest& r) { r.mutable_scan()->mutable_lasers(0)->set_ranges(3, -1.0F); },
       "scan.lasers[0].ranges[3] is -1, must be >= 0 (NaN or +-inf mean no return)"},
      {[](v1::LocalizeRequest& r) {
         r.mutable_scan()->mutable_lasers(0)->set_angle_increment(0.0);
       },
       "scan.lasers[0].angle_increment is 0, must be > 0 and <= 6.283185307179586 rad (one "
       "turn)"},
      {[](v1::LocalizeRequest& r) { r.mutable_scan()->clear_lasers(); }, "scan has no lasers"},
      {[](v1::LocalizeRequest& r) { *r.mutable_scan() = testing::simple_scan(100); },
       "scan has 100 beams, the server allows 64"},
      {[](v1::LocalizeRequest& r) { r.set_timestamp(std::nan("")); }, "timestamp is NaN"},
      {[](v1::LocalizeRequest& r) { r.mutable_odometry()->set_dtheta(std::nan("")); },
       "odometry.dtheta is NaN"},
  };
  grpc::ClientContext context;
  auto stream = h.sessions().Localize(&context);
  ASSERT_TRUE(stream->Write(localize_request(id, 1)));
  v1::PoseEstimate estimate;
  ASSERT_TRUE(stream->Read(&estimate));
  EXPECT_EQ(estimate.status(), v1::STATUS_LOCALIZED);
  uint64_t sequence = 1;
  for (const Bad& b : bad) {
    v1::LocalizeRequest r = localize_request(id, ++sequence, 0.1);
    b.mutate(r);
    ASSERT_TRUE(stream->Write(r)) << b.rejection;
    ASSERT_TRUE(stream->Read(&estimate)) << b.rejection;
    EXPECT_EQ(estimate.sequence(), sequence);
    EXPECT_EQ(estimate.status(), v1::STATUS_REJECTED);
    EXPECT_EQ(estimate.rejection(), b.rejection);
    EXPECT_FALSE(estimate.has_pose());
  }
  // NaN readings are "no return" (types.proto): localized, not rejected.
  v1::LocalizeRequest nan_readings = localize_request(id, ++sequence, 0.1);
  nan_readings.mutable_scan()->mutable_lasers(0)->set_ranges(2, std::nanf(""));
  ASSERT_TRUE(stream->Write(nan_readings));
  ASSERT_TRUE(stream->Read(&estimate));
  EXPECT_EQ(estimate.sequence(), sequence);
  EXPECT_EQ(estimate.status(), v1::STATUS_LOCALIZED);
  EXPECT_TRUE(estimate.rejection().empty());
  stream->WritesDone();
  EXPECT_TRUE(stream->Finish().ok());

  // Two scans reached the localizer; the second carries the motion of the five
  // rejected scans whose odometry was valid, plus its own.
  {
    std::lock_guard<std::mutex> lock(log->mutex);
    ASSERT_EQ(log->deltas.size(), 2U);
    EXPECT_NEAR(log->deltas[1].x, 0.1 * 6, 1e-12);
  }
  const v1::SessionInfo info = h.get_session(id);
  EXPECT_EQ(info.counters().rejected(), bad.size());
  EXPECT_EQ(info.counters().scans(), bad.size() + 2);
  EXPECT_EQ(info.last_status(), v1::STATUS_LOCALIZED);
}

TEST(PsolocServer, MapsPersistAcrossRestartsAndInUseMapsCannotBeDeleted) {
  const fs::path dir = testing::make_temp_dir("server");
  auto log = std::make_shared<FakeLog>();
  ServerOptions options;
  options.data_dir = dir;
  options.localizer_factory = testing::fake_factory(log);
  std::string id;
  {
    ServerHarness h(options);
    ASSERT_TRUE(h.ok()) << h.error();
    v1::PutMapResponse put;
    ASSERT_TRUE(h.put_map(room_map("lab"), &put).ok());
    EXPECT_FALSE(put.replaced());
    EXPECT_EQ(put.info().kind(), "walls");
    id = h.create_session("lab");
    ASSERT_FALSE(id.empty());

    grpc::ClientContext c1;
    v1::DeleteMapRequest del;
    del.set_name("lab");
    v1::DeleteMapResponse deleted;
    const grpc::Status in_use = h.maps().DeleteMap(&c1, del, &deleted);
    EXPECT_EQ(in_use.error_code(), grpc::StatusCode::FAILED_PRECONDITION);
    EXPECT_NE(in_use.error_message().find("used by open session " + id), std::string::npos)
        << in_use.error_message();

    // Replacing is allowed; the open session keeps its own copy and keeps working.
    ASSERT_TRUE(h.put_map(testing::grid_map("lab"), &put).ok());
    EXPECT_TRUE(put.replaced());
    grpc::ClientContext c2;
    auto stream = h.sessions().Localize(&c2);
    ASSERT_TRUE(stream->Write(localize_request(id, 1)));
    v1::PoseEstimate estimate;
    ASSERT_TRUE(stream->Read(&estimate));
    stream->WritesDone();
    EXPECT_TRUE(stream->Finish().ok());
    ASSERT_TRUE(h.put_map(room_map("lab")).ok());

    grpc::ClientContext c3;
    v1::CloseSessionRequest close;
    close.set_id(id);
    v1::CloseSessionResponse closed;
    ASSERT_TRUE(h.sessions().CloseSession(&c3, close, &closed).ok());
    ASSERT_TRUE(h.put_map(room_map("second")).ok());
    grpc::ClientContext c4;
    del.set_name("second");
    EXPECT_TRUE(h.maps().DeleteMap(&c4, del, &deleted).ok());
  }
  ServerHarness restarted(options);
  ASSERT_TRUE(restarted.ok());
  grpc::ClientContext context;
  v1::ListMapsResponse list;
  ASSERT_TRUE(restarted.maps().ListMaps(&context, {}, &list).ok());
  ASSERT_EQ(list.maps_size(), 1);
  EXPECT_EQ(list.maps(0).name(), "lab");
  EXPECT_EQ(list.maps(0).kind(), "walls");
  grpc::ClientContext get_context;
  v1::GetMapRequest get;
  get.set_name("lab");
  v1::GetMapResponse got;
  ASSERT_TRUE(restarted.maps().GetMap(&get_context, get, &got).ok());
  EXPECT_EQ(got.map().SerializeAsString(), room_map("lab").SerializeAsString());
  fs::remove_all(dir);
}

TEST(PsolocServer, MaxSessionsIsEnforced) {
  ServerOptions options;
  options.localizer_factory = testing::fake_factory(std::make_shared<FakeLog>());
  options.limits.max_sessions = 2;
  ServerHarness h(options);
  ASSERT_TRUE(h.put_map(room_map("room")).ok());
  EXPECT_FALSE(h.create_session("room").empty());
  EXPECT_FALSE(h.create_session("room").empty());
  grpc::Status status;
  h.create_session("room", &status);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED);
  grpc::ClientContext context;
  v1::ListSessionsResponse list;
  ASSERT_TRUE(h.sessions().ListSessions(&context, {}, &list).ok());
  EXPECT_EQ(list.sessions_size(), 2);
}

TEST(PsolocServer, IdleSessionsExpire) {
  auto log = std::make_shared<FakeLog>();
  ServerOptions options;
  options.localizer_factory = testing::fake_factory(log);
  options.idle_timeout_s = 0.1;
  ServerHarness h(options);
  ASSERT_TRUE(h.put_map(room_map("room")).ok());
  const std::string id = h.create_session("room");
  ASSERT_FALSE(id.empty());
  EXPECT_TRUE(testing::eventually([&] {
    grpc::Status status;
    h.get_session(id, &status);
    return status.error_code() == grpc::StatusCode::NOT_FOUND;
  }));
  EXPECT_TRUE(testing::eventually([&] {
    std::lock_guard<std::mutex> lock(log->mutex);
    return log->destroyed == 1;
  }));
}

v1::LocalizeOnceRequest bundled_pair_request() {
  const std::vector<Pose2> path = bundled_m_poses();
  const RayWorld world = RayWorld::from_walls(bundled_workspace());
  const LidarLayout layout = single270_lidar_layout();
  v1::LocalizeOnceRequest request;
  request.set_map_name("lab");
  *request.mutable_first() = to_proto(simulate_scan(world, path[0], layout));
  *request.mutable_second() = to_proto(simulate_scan(world, path[1], layout));
  *request.mutable_odometry() = to_odometry_proto(Pose2::between(path[0], path[1]));
  return request;
}

TEST(PsolocServer, LocalizeOnceWithTheRealLocalizer) {
  // An Algorithm 4 pair (room_preset(): the paper's room has no look-alike).
  ServerHarness h;
  ASSERT_TRUE(h.ok()) << h.error();
  ASSERT_TRUE(h.put_map(to_proto(Map(bundled_workspace()), "lab")).ok());
  const std::vector<Pose2> path = bundled_m_poses();
  v1::LocalizeOnceRequest request = bundled_pair_request();
  *request.mutable_config() = to_proto(room_preset());
  request.mutable_config()->set_seed(7);
  v1::LocalizeOnceResponse response;
  const grpc::Status status = localize_once_status(h, request, &response);
  ASSERT_TRUE(status.ok()) << status.error_message();
  EXPECT_EQ(response.status(), v1::STATUS_LOCALIZED);
  const auto pose = [](const v1::Pose2& p) { return Pose2(p.x(), p.y(), p.theta()); };
  EXPECT_THAT(pose(response.first_pose()), testing::PoseNear(path[0], 0.15, 0.26));
  EXPECT_THAT(pose(response.second_pose()), testing::PoseNear(path[1], 0.15, 0.26));
  EXPECT_GT(response.evaluations(), 0U);
}

TEST(PsolocServer, LocalizeOnceWithTheDefaultNeverPromisesAWrongPose) {
  // The default verifies only a hypothesis that dominates over several scans
  // (GlobalLocalizer): a pair answers with its best guess, and a LOCALIZED one
  // must be right.
  ServerHarness h;
  ASSERT_TRUE(h.ok()) << h.error();
  ASSERT_TRUE(h.put_map(to_proto(Map(bundled_workspace()), "lab")).ok());
  const std::vector<Pose2> path = bundled_m_poses();
  v1::LocalizeOnceRequest request = bundled_pair_request();
  request.mutable_config()->set_seed(7);
  v1::LocalizeOnceResponse response;
  const grpc::Status status = localize_once_status(h, request, &response);
  ASSERT_TRUE(status.ok()) << status.error_message();
  EXPECT_NE(response.status(), v1::STATUS_UNSPECIFIED);
  ASSERT_TRUE(response.has_second_pose());
  if (response.status() == v1::STATUS_LOCALIZED) {
    const auto& p = response.second_pose();
    EXPECT_THAT(Pose2(p.x(), p.y(), p.theta()), testing::PoseNear(path[1], 0.15, 0.26));
  }
  EXPECT_GT(response.evaluations(), 0U);
}

TEST(PsolocServer, BearerTokenGuardsEveryRpcButHealth) {
  ServerOptions options;
  options.token = "s3cret-token";
  options.localizer_factory = testing::fake_factory(std::make_shared<FakeLog>());
  ServerHarness h(options);
  ASSERT_TRUE(h.ok());
  const auto list_maps = [&](const char* authorization) {
    grpc::ClientContext context;
    if (authorization != nullptr) context.AddMetadata("authorization", authorization);
    v1::ListMapsResponse list;
    return h.maps().ListMaps(&context, {}, &list);
  };
  EXPECT_EQ(list_maps(nullptr).error_code(), grpc::StatusCode::UNAUTHENTICATED);
  EXPECT_EQ(list_maps("Bearer wrong").error_code(), grpc::StatusCode::UNAUTHENTICATED);
  EXPECT_EQ(list_maps("s3cret-token").error_code(), grpc::StatusCode::UNAUTHENTICATED);
  EXPECT_EQ(list_maps("Bearer s3cret-token2").error_code(), grpc::StatusCode::UNAUTHENTICATED);
  EXPECT_TRUE(list_maps("Bearer s3cret-token").ok());
  const grpc::Status denied = list_maps("Bearer wrong");
  EXPECT_EQ(denied.error_message().find("s3cret"), std::string::npos);

  EXPECT_EQ(stream_status(h, localize_request(std::string(32, 'a'), 1)).error_code(),
            grpc::StatusCode::UNAUTHENTICATED);
  EXPECT_EQ(h.put_map(room_map()).error_code(), grpc::StatusCode::UNAUTHENTICATED);
  grpc::Status health;
  EXPECT_EQ(testing::health_check(h.channel(), &health), 1) << health.error_message();
}

TEST(TokenAuth, ConstantTimeEqual) {
  EXPECT_TRUE(constant_time_equal("abc", "abc"));
  EXPECT_FALSE(constant_time_equal("abc", "abd"));
  EXPECT_FALSE(constant_time_equal("abc", "abcd"));
  EXPECT_FALSE(constant_time_equal("", "a"));
  EXPECT_TRUE(constant_time_equal("", ""));
}

TEST(PsolocServer, ServesOverTlsWithASelfSignedCertificate) {
  if (std::system("openssl version > /dev/null 2>&1") != 0) {
    GTEST_SKIP() << "the openssl command line tool is not installed";
  }
  const fs::path dir = testing::make_temp_dir("tls");
  const std::string command =
      "openssl req -x509 -newkey rsa:2048 -nodes -days 1 -subj /CN=localhost "
      "-addext subjectAltName=DNS:localhost,IP:127.0.0.1 -keyout " +
      (dir / "key.pem").string() + " -out " + (dir / "cert.pem").string() + " > /dev/null 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  ServerOptions options;
  options.tls_cert_file = dir / "cert.pem";
  options.tls_key_file = dir / "key.pem";
  PsolocServer server;
  options.listen = "127.0.0.1:0";
  Result<int> port = server.start(options);
  ASSERT_TRUE(port.ok()) << port.error();

  std::ifstream in(dir / "cert.pem");
  std::ostringstream pem;
  pem << in.rdbuf();
  const std::string cert = pem.str();
  grpc::SslCredentialsOptions ssl;
  ssl.pem_root_certs = cert;
  grpc::ChannelArguments args;
  args.SetSslTargetNameOverride("localhost");
  auto secure = grpc::CreateCustomChannel(server.address(), grpc::SslCredentials(ssl), args);
  auto stub = v1::MapService::NewStub(secure);
  grpc::ClientContext context;
  v1::ListMapsResponse list;
  EXPECT_TRUE(stub->ListMaps(&context, {}, &list).ok());

  auto plain = grpc::CreateChannel(server.address(), grpc::InsecureChannelCredentials());
  auto plain_stub = v1::MapService::NewStub(plain);
  grpc::ClientContext plain_context;
  plain_context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(5));
  EXPECT_FALSE(plain_stub->ListMaps(&plain_context, {}, &list).ok());
  server.shutdown();
  fs::remove_all(dir);
}

TEST(PsolocServer, TlsNeedsCertAndKey) {
  ServerOptions options;
  options.listen = "127.0.0.1:0";
  options.tls_cert_file = "/nonexistent/cert.pem";
  PsolocServer server;
  Result<int> port = server.start(options);
  ASSERT_FALSE(port.ok());
  EXPECT_EQ(port.error(), "TLS needs both --tls-cert and --tls-key");
}

// grpcurl and similar tools list and call the services through server reflection.
// Asked here with a generic call, as grpcurl does: no generated reflection stubs.
TEST(PsolocServer, ServesReflectionListingEveryService) {
  ServerHarness h;
  ASSERT_TRUE(h.ok()) << h.error();
  grpc::GenericStub stub(h.channel());
  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(10));
  grpc::CompletionQueue queue;
  const auto step = [&queue](auto&& start) {
    void* tag = nullptr;
    bool ok = false;
    start(reinterpret_cast<void*>(1));
    return queue.Next(&tag, &ok) && ok;
  };
  std::unique_ptr<grpc::GenericClientAsyncReaderWriter> call = stub.PrepareCall(
      &context, "/grpc.reflection.v1alpha.ServerReflection/ServerReflectionInfo", &queue);
  ASSERT_TRUE(step([&](void* tag) { call->StartCall(tag); }));
  // ServerReflectionRequest{list_services: ""}: field 7, length-delimited, empty.
  const std::string list_services("\x3a\x00", 2);
  grpc::Slice slice(list_services);
  grpc::ByteBuffer request(&slice, 1);
  ASSERT_TRUE(step([&](void* tag) { call->Write(request, tag); }));
  ASSERT_TRUE(step([&](void* tag) { call->WritesDone(tag); }));
  grpc::ByteBuffer response;
  ASSERT_TRUE(step([&](void* tag) { call->Read(&response, tag); }));
  std::vector<grpc::Slice> slices;
  ASSERT_TRUE(response.Dump(&slices).ok());
  std::string bytes;
  for (const grpc::Slice& s : slices)
    bytes.append(reinterpret_cast<const char*>(s.begin()), s.size());
  for (const char* service :
       {"psoloc.v1.MapService", "psoloc.v1.SessionService", "grpc.health.v1.Health",
        "grpc.reflection.v1alpha.ServerReflection"}) {
    EXPECT_NE(bytes.find(service), std::string::npos) << service;
  }
  grpc::Status status;
  ASSERT_TRUE(step([&](void* tag) { call->Finish(&status, tag); }));
  EXPECT_TRUE(status.ok()) << status.error_message();
  queue.Shutdown();
  void* tag = nullptr;
  bool ok = false;
  while (queue.Next(&tag, &ok)) {
  }
}

TEST(PsolocServer, GracefulShutdownWithCallsInFlight) {
  auto gate = std::make_shared<Gate>(0);
  auto log = std::make_shared<FakeLog>();
  ServerOptions options;
  options.localizer_factory = testing::fake_factory(log, gate);
  options.shutdown_deadline_s = 20.0;
  auto h = std::make_unique<ServerHarness>(options);
  ASSERT_TRUE(h->ok());
  ASSERT_TRUE(h->put_map(room_map("room")).ok());
  const std::string id = h->create_session("room");

  // A stream whose scan is held in compute, and a LocalizeOnce held too.
  grpc::ClientContext stream_context;
  auto stream = h->sessions().Localize(&stream_context);
  ASSERT_TRUE(stream->Write(localize_request(id, 1)));
  ASSERT_TRUE(gate->wait_for_waiters(1));
  v1::LocalizeOnceRequest once;
  once.set_map_name("room");
  *once.mutable_first() = testing::simple_scan();
  *once.mutable_second() = testing::simple_scan();
  auto once_result = std::async(std::launch::async, [&] { return localize_once_status(*h, once); });
  ASSERT_TRUE(gate->wait_for_waiters(2));

  std::thread stopper([&] { h->server().shutdown(); });
  v1::PoseEstimate estimate;
  EXPECT_FALSE(stream->Read(&estimate));
  EXPECT_EQ(stream->Finish().error_code(), grpc::StatusCode::CANCELLED);
  gate->open();  // let the computations end so the pool drains
  EXPECT_TRUE(once_result.get().ok());
  stopper.join();
  EXPECT_EQ(h->server().sessions(), nullptr);  // everything released
  std::lock_guard<std::mutex> lock(log->mutex);
  EXPECT_EQ(log->instances, log->destroyed);
}

}  // namespace
}  // namespace psoloc
