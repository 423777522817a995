// Fault tests against the real psoloc-server binary run as a child process (issue 6):
// killed clients, a slow consumer, SIGKILL during Puts, SIGTERM with calls in
// flight, an unwritable data dir, and TLS + token. Each prints what it measured
// ("[measured] ...") for the reliability report. ctest -L fault.

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <future>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "psoloc/client/se2.h"
#include "tests/client/client_test_support.h"
#include "tests/server/process/server_process.h"
#include "tests/server/server_test_support.h"
#include "tests/support/sanitizers.h"
#include "tools/lab/link/link_proxy.h"

namespace psoloc {
namespace {

namespace fs = std::filesystem;
using testing::ChildOptions;
using testing::ChildProcess;
using testing::deadline_in;
using testing::ServerProcess;
using Clock = std::chrono::steady_clock;
using LocalizeStream = grpc::ClientReaderWriter<v1::LocalizeRequest, v1::PoseEstimate>;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

void report(const std::string& what) { std::cout << "[measured] " << what << std::endl; }

// A width x height grid map whose cells all hold `fill`, `resolution_m` per cell.
v1::Map grid(const std::string& name, uint32_t width, uint32_t height, char fill,
             double resolution_m) {
  v1::Map map;
  map.set_name(name);
  v1::OccupancyGrid* g = map.mutable_grid();
  g->set_width(width);
  g->set_height(height);
  g->set_resolution(resolution_m);
  g->set_cells(std::string(static_cast<size_t>(width) * height, fill));
  return map;
}

v1::SessionConfig odometry_config() {
  v1::SessionConfig config;
  config.set_optimizer("odometry");  // cheap: the tests are about the server
  return config;
}

grpc::Status put_map(ServerProcess& server, const v1::Map& map) {
  grpc::ClientContext context;
  context.set_deadline(deadline_in(60));
  v1::PutMapRequest request;
  *request.mutable_map() = map;
  v1::PutMapResponse response;
  return server.maps().PutMap(&context, request, &response);
}

grpc::Status get_map(ServerProcess& server, const std::string& name, v1::Map* map) {
  grpc::ClientContext context;
  context.set_deadline(deadline_in(60));
  v1::GetMapRequest request;
  request.set_name(name);
  v1::GetMapResponse response;
  grpc::Status status = server.maps().GetMap(&context, request, &response);
  *map = response.map();
  return status;
}

grpc::Status list_maps(ServerProcess& server, std::vector<std::string>* names) {
  grpc::ClientContext context;
  context.set_deadline(deadline_in(30));
  v1::ListMapsResponse response;
  grpc::Status status = server.maps().ListMaps(&context, {}, &response);
  names->clear();
  for (const v1::MapInfo& info : response.maps()) names->push_back(info.name());
  return status;
}

std::string create_session(ServerProcess& server, const std::string& map_name,
                           const v1::SessionConfig& config = odometry_config()) {
  grpc::ClientContext context;
  context.set_deadline(deadline_in(30));
  v1::CreateSessionRequest request;
  request.set_map_name(map_name);
  *request.mutable_config() = config;
  v1::CreateSessionResponse response;
  const grpc::Status status = server.sessions().CreateSession(&context, request, &response);
  EXPECT_TRUE(status.ok()) << status.error_message();
  return response.session().id();
}

grpc::Status get_session(ServerProcess& server, const std::string& id, v1::SessionInfo* info) {
  grpc::ClientContext context;
  context.set_deadline(deadline_in(30));
  v1::GetSessionRequest request;
  request.set_id(id);
  v1::GetSessionResponse response;
  grpc::Status status = server.sessions().GetSession(&context, request, &response);
  *info = response.session();
  return status;
}

// A Localize stream on a raw stub (no SDK), so a test controls every read.
struct RawStream {
  explicit RawStream(v1::SessionService::Stub& stub) : stream(stub.Localize(&context)) {}
  ~RawStream() {
    if (finished) return;
    context.TryCancel();
    (void)stream->Finish();
  }
  RawStream(const RawStream&) = delete;
  RawStream& operator=(const RawStream&) = delete;
  grpc::Status finish() {
    finished = true;
    return stream->Finish();
  }
  // Sends one request and reads one estimate; false when the stream ended.
  bool exchange(const v1::LocalizeRequest& request, v1::PoseEstimate* estimate) {
    return stream->Write(request) && stream->Read(estimate);
  }
  grpc::ClientContext context;
  std::unique_ptr<LocalizeStream> stream;
  bool finished = false;
};

class ServerFault : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = testing::make_temp_dir("fault"); }
  void TearDown() override {
    std::error_code ec;
    for (const fs::path& dir : {dir_, dir_ / "maps"}) {
      fs::permissions(dir, fs::perms::owner_all, fs::perm_options::add, ec);
    }
    if (!HasFailure()) fs::remove_all(dir_, ec);  // kept on failure: the server logs
  }

  // Starts the binary with `flags`; its output goes to dir_/server-<n>.log.
  std::unique_ptr<ServerProcess> start(const std::vector<std::string>& flags,
                                       ChildOptions child = {}) {
    const fs::path log = dir_ / ("server-" + std::to_string(++started_) + ".log");
    Result<std::unique_ptr<ServerProcess>> server =
        ServerProcess::start(flags, log, std::move(child));
    if (!server.ok()) {
      ADD_FAILURE() << server.error();
      return nullptr;
    }
    return std::move(server).value();
  }

  fs::path dir_;
  int started_ = 0;
};

TEST(ServerProcess, StartsWithListenAndDataDirServesAndExitsZeroOnSigint) {
  const fs::path dir = testing::make_temp_dir("process");
  const fs::path data = dir / "maps";
  Result<std::unique_ptr<ServerProcess>> started =
      ServerProcess::start({"--data-dir", data.string()}, dir / "server.log");
  ASSERT_TRUE(started.ok()) << started.error();
  ServerProcess& server = **started;
  EXPECT_EQ(server.address().rfind("127.0.0.1:", 0), 0U) << server.address();
  ASSERT_TRUE(put_map(server, testing::room_map("room")).ok());
  std::vector<std::string> names;
  ASSERT_TRUE(list_maps(server, &names).ok());
  EXPECT_EQ(names, std::vector<std::string>{"room"});
  EXPECT_TRUE(fs::exists(data / "room.map"));

  const auto signalled = Clock::now();
  ASSERT_TRUE(server.process().send_signal(SIGINT));
  const std::optional<testing::ExitStatus> exit =
      server.process().wait_for_exit(std::chrono::seconds(10));
  ASSERT_TRUE(exit.has_value()) << "still running 10 s after SIGINT";
  EXPECT_TRUE(exit->exited && exit->code == 0) << exit->to_string();
  report("SIGINT idle server exit in " + std::to_string(seconds_since(signalled)) + " s");
  const std::string output = server.process().output();
  EXPECT_NE(output.find("received signal 2"), std::string::npos) << output;
  EXPECT_NE(output.find("psoloc-server: stopped"), std::string::npos) << output;
  fs::remove_all(dir);
}

TEST_F(ServerFault, KilledClientLeavesOthersServingAndItsSessionReattachableUntilIdleTimeout) {
  constexpr double kIdleTimeoutS = 5.0;
  std::unique_ptr<ServerProcess> server = start({"--idle-timeout", "5"});
  ASSERT_NE(server, nullptr);
  ASSERT_TRUE(put_map(*server, testing::room_map("room")).ok());
  const std::string victim = create_session(*server, "room");
  const std::string other = create_session(*server, "room");

  ChildOptions client;
  client.argv = {testing::built_binary("tests/psoloc_test_stream_client").string(),
                 server->address(), victim};
  client.output_file = dir_ / "client.log";
  Result<std::unique_ptr<ChildProcess>> robot = ChildProcess::spawn(client);
  ASSERT_TRUE(robot.ok()) << robot.error();
  ASSERT_TRUE((*robot)->wait_for_line("first estimate", std::chrono::seconds(30)))
      << (*robot)->output();

  RawStream other_stream(server->sessions());
  v1::PoseEstimate estimate;
  ASSERT_TRUE(other_stream.exchange(testing::localize_request(other, 1), &estimate));

  const testing::ExitStatus killed = (*robot)->kill_and_wait();
  EXPECT_EQ(killed.signal, SIGKILL) << killed.to_string();
  v1::SessionInfo info;
  ASSERT_TRUE(get_session(*server, victim, &info).ok());
  const uint64_t scans_before = info.counters().scans();
  EXPECT_GT(scans_before, 0U);

  // The other session keeps being served.
  for (uint64_t seq = 2; seq <= 20; ++seq) {
    ASSERT_TRUE(other_stream.exchange(testing::localize_request(other, seq, 0.01), &estimate));
    EXPECT_EQ(estimate.sequence(), seq);
  }

  // The killed robot's session re-attaches by id once the server has seen the
  // broken connection (FAILED_PRECONDITION until then).
  const auto killed_at = Clock::now();
  std::unique_ptr<RawStream> again;
  ASSERT_TRUE(testing::eventually([&] {
    again = std::make_unique<RawStream>(server->sessions());
    if (again->exchange(testing::localize_request(victim, 1000, 0.01), &estimate)) return true;
    const grpc::Status status = again->finish();
    EXPECT_EQ(status.error_code(), grpc::StatusCode::FAILED_PRECONDITION) << status.error_message();
    return false;
  }));
  report("killed client's session re-attachable after " + std::to_string(seconds_since(killed_at)) +
         " s");
  EXPECT_EQ(estimate.sequence(), 1000U);
  ASSERT_TRUE(get_session(*server, victim, &info).ok());
  EXPECT_EQ(info.counters().scans(), scans_before + 1);

  // Detached again, it stays until the idle timeout, then it is gone.
  again->stream->WritesDone();
  ASSERT_TRUE(again->finish().ok());
  const auto detached_at = Clock::now();
  ASSERT_TRUE(get_session(*server, victim, &info).ok()) << "expired before the idle timeout";
  grpc::Status gone;
  ASSERT_TRUE(testing::eventually([&] {
    gone = get_session(*server, victim, &info);
    return gone.error_code() == grpc::StatusCode::NOT_FOUND;
  })) << gone.error_message();
  report("detached session expired after " + std::to_string(seconds_since(detached_at)) +
         " s (idle timeout " + std::to_string(kIdleTimeoutS) + " s)");

  // The attached one does not expire and is still served.
  ASSERT_TRUE(other_stream.exchange(testing::localize_request(other, 21, 0.01), &estimate));
  EXPECT_EQ(estimate.sequence(), 21U);
  other_stream.stream->WritesDone();
  EXPECT_TRUE(other_stream.finish().ok());
}

TEST_F(ServerFault, SlowConsumerThatNeverReadsKeepsServerMemoryBounded) {
  std::unique_ptr<ServerProcess> server = start({});
  ASSERT_NE(server, nullptr);
  ASSERT_TRUE(put_map(*server, testing::room_map("room")).ok());
  const std::string id = create_session(*server, "room");

  constexpr int kBeams = 4000;         // 16 kB of ranges per scan
  constexpr uint64_t kWarmup = 500;    // scans before the baseline RSS
  constexpr uint64_t kScans = 10'000;  // then this many more: 160 MB of scans
  constexpr uint64_t kBoundKib = uint64_t{64} * 1024;
  grpc::ClientContext context;
  std::unique_ptr<LocalizeStream> stream = server->sessions().Localize(&context);
  v1::LocalizeRequest request = testing::localize_request(id, 0, 0.001);
  *request.mutable_scan() = testing::simple_scan(kBeams);
  const auto send = [&](uint64_t from, uint64_t to) {
    for (uint64_t seq = from; seq < to; ++seq) {
      request.set_sequence(seq);
      request.set_timestamp(static_cast<double>(seq));
      if (!stream->Write(request)) return false;  // never Read: a slow consumer
    }
    return true;
  };
  const auto received = [&](uint64_t n) {
    return testing::eventually([&] {
      v1::SessionInfo info;
      return get_session(*server, id, &info).ok() && info.counters().scans() >= n;
    });
  };
  ASSERT_TRUE(send(0, kWarmup));
  ASSERT_TRUE(received(kWarmup));
  const std::optional<uint64_t> baseline = server->process().rss_kib();
  ASSERT_TRUE(baseline.has_value());

  ASSERT_TRUE(send(kWarmup, kWarmup + kScans));
  ASSERT_TRUE(received(kWarmup + kScans));
  const std::optional<uint64_t> after = server->process().rss_kib();
  ASSERT_TRUE(after.has_value());
  v1::SessionInfo info;
  ASSERT_TRUE(get_session(*server, id, &info).ok());
  const uint64_t scan_bytes = request.ByteSizeLong() * kScans;
  report("slow consumer: " + std::to_string(kScans) + " scans (" +
         std::to_string(scan_bytes >> 20) + " MiB) sent unread; server RSS " +
         std::to_string(*baseline) + " -> " + std::to_string(*after) + " KiB; answered " +
         std::to_string(info.counters().answered()) + " dropped " +
         std::to_string(info.counters().dropped()));
  if (testing::kAddressSanitizer) {
    report(testing::kRssUnderAsanMessage);
  } else {
    EXPECT_LT(*after, *baseline + kBoundKib) << "server RSS grew with the unread stream";
  }
  // The coalescing kept up: every scan is counted, most were coalesced away while
  // the unread stream held the server's writes.
  EXPECT_EQ(info.counters().scans(), kWarmup + kScans);
  EXPECT_GT(info.counters().dropped(), 0U);

  context.TryCancel();
  (void)stream->Finish();
  grpc::Status health;
  EXPECT_EQ(testing::health_check(server->channel(), &health), 1) << health.error_message();
}

TEST_F(ServerFault, SigkillDuringPutLeavesTheOldOrTheNewMapNeverAPartialOne) {
  const fs::path data = dir_ / "maps";
  const v1::Map old_map = grid("big", 2000, 2000, 0, 0.05);         // 4 MB
  const v1::Map new_map = grid("big", 3000, 3000, char{100}, 0.1);  // 9 MB
  const std::string old_bytes = old_map.SerializeAsString();
  const std::string new_bytes = new_map.SerializeAsString();
  // Delays after the Put is issued, ms: this is the fault's timing, not a wait.
  const std::vector<int> kill_after_ms = {0, 10, 30, 60, 100, 150, 250, 400, 800, 1500, 3000};
  int saw_old = 0;
  int saw_new = 0;
  for (int delay_ms : kill_after_ms) {
    SCOPED_TRACE("kill " + std::to_string(delay_ms) + " ms into the Put");
    std::unique_ptr<ServerProcess> server = start({"--data-dir", data.string()});
    ASSERT_NE(server, nullptr);
    ASSERT_TRUE(put_map(*server, old_map).ok());  // acknowledged: must survive
    auto put = std::async(std::launch::async, [&] { return put_map(*server, new_map); });
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
    server->process().kill_and_wait();
    const grpc::Status put_status = put.get();

    std::unique_ptr<ServerProcess> restarted = start({"--data-dir", data.string()});
    ASSERT_NE(restarted, nullptr);
    v1::Map stored;
    const grpc::Status got = get_map(*restarted, "big", &stored);
    ASSERT_TRUE(got.ok()) << got.error_message();
    const std::string bytes = stored.SerializeAsString();
    const bool is_old = bytes == old_bytes;
    const bool is_new = bytes == new_bytes;
    EXPECT_TRUE(is_old || is_new) << "a partial map: " << bytes.size() << " bytes";
    if (put_status.ok()) {
      EXPECT_TRUE(is_new) << "an acknowledged Put was lost";
    }
    saw_old += is_old ? 1 : 0;
    saw_new += is_new ? 1 : 0;
    for (const fs::directory_entry& entry : fs::directory_iterator(data)) {
      EXPECT_EQ(entry.path().extension(), ".map") << "left behind: " << entry.path();
    }
    restarted->process().kill_and_wait();
    // The next round starts from the old version again.
  }
  report("SIGKILL during Put x" + std::to_string(kill_after_ms.size()) + ": old " +
         std::to_string(saw_old) + ", new " + std::to_string(saw_new) + ", partial 0");
}

TEST_F(ServerFault, SigtermWithCallsInFlightExitsZeroWithinTenSeconds) {
  std::unique_ptr<ServerProcess> server = start({"--log-level", "debug"});
  ASSERT_NE(server, nullptr);
  ASSERT_TRUE(put_map(*server, testing::room_map("room")).ok());
  const std::string cheap = create_session(*server, "room");
  const std::string real = create_session(*server, "room", v1::SessionConfig{});

  // Two robots streaming until the server ends their streams.
  std::atomic<int> answered{0};
  const auto robot = [&](const std::string& id) {
    RawStream stream(server->sessions());
    v1::PoseEstimate estimate;
    for (uint64_t seq = 1; stream.exchange(testing::localize_request(id, seq, 0.01), &estimate);
         ++seq) {
      ++answered;
    }
    return stream.finish();
  };
  auto cheap_robot = std::async(std::launch::async, robot, cheap);
  auto real_robot = std::async(std::launch::async, robot, real);
  // And a LocalizeOnce with the largest config the limits allow, in flight when the
  // signal arrives.
  v1::LocalizeOnceRequest once;
  once.set_map_name("room");
  const auto set = [&once](const std::string& key, int64_t value) {
    v1::ConfigOverride* o = once.mutable_config()->add_overrides();
    o->set_key(key);
    o->set_integer(value);
  };
  set("optimizer.pso.population", 10'000);
  set("optimizer.iterations", 100'000);
  set("optimizer.early_stop_iterations", 0);  // never stop early
  *once.mutable_first() = testing::simple_scan();
  *once.mutable_second() = testing::simple_scan();
  auto once_result = std::async(std::launch::async, [&] {
    grpc::ClientContext context;
    context.set_deadline(deadline_in(120));
    v1::LocalizeOnceResponse response;
    return server->sessions().LocalizeOnce(&context, once, &response);
  });
  ASSERT_TRUE(
      server->process().wait_for_line("event=localize_once_start", std::chrono::seconds(30)));
  ASSERT_TRUE(testing::eventually([&] { return answered.load() >= 10; }));

  const auto signalled = Clock::now();
  ASSERT_TRUE(server->process().send_signal(SIGTERM));
  const std::optional<testing::ExitStatus> exit =
      server->process().wait_for_exit(std::chrono::seconds(10));
  const double took_s = seconds_since(signalled);
  ASSERT_TRUE(exit.has_value()) << "still running 10 s after SIGTERM";
  EXPECT_TRUE(exit->exited && exit->code == 0) << exit->to_string();
  report("SIGTERM with 2 streams + 1 LocalizeOnce in flight: exit " + exit->to_string() +
         " after " + std::to_string(took_s) + " s");
  EXPECT_FALSE(cheap_robot.get().ok());
  EXPECT_FALSE(real_robot.get().ok());
  // The LocalizeOnce either finished within the shutdown deadline or was cancelled;
  // either way its client got an answer rather than a hang.
  const grpc::Status once_status = once_result.get();
  report("in-flight LocalizeOnce ended with " +
         (once_status.ok() ? std::string("OK") : once_status.error_message()));
  const std::string output = server->process().output();
  EXPECT_NE(output.find("received signal 15"), std::string::npos) << output;
}

TEST_F(ServerFault, FullDataDirFailsThePutClearlyAndTheServerKeepsServing) {
  // A "full" disk as root too: RLIMIT_FSIZE on the server, SIGXFSZ ignored, so the
  // write fails with EFBIG ("File too large") once a file passes 1 MiB.
  const fs::path data = dir_ / "maps";
  ChildOptions child;
  child.max_file_bytes = 1 << 20;
  std::unique_ptr<ServerProcess> server = start({"--data-dir", data.string()}, child);
  ASSERT_NE(server, nullptr);
  const grpc::Status failed = put_map(*server, grid("big", 1500, 1000, 0, 0.05));
  EXPECT_EQ(failed.error_code(), grpc::StatusCode::INTERNAL);
  EXPECT_NE(failed.error_message().find(data.string()), std::string::npos)
      << failed.error_message();
  EXPECT_NE(failed.error_message().find("File too large"), std::string::npos)
      << failed.error_message();
  report("full data dir Put: " + failed.error_message());

  ASSERT_TRUE(put_map(*server, testing::room_map("room")).ok());  // small writes still work
  std::vector<std::string> names;
  ASSERT_TRUE(list_maps(*server, &names).ok());
  EXPECT_EQ(names, std::vector<std::string>{"room"});
  for (const fs::directory_entry& entry : fs::directory_iterator(data)) {
    EXPECT_EQ(entry.path().filename(), "room.map") << "left behind: " << entry.path();
  }
  RawStream stream(server->sessions());
  v1::PoseEstimate estimate;
  EXPECT_TRUE(
      stream.exchange(testing::localize_request(create_session(*server, "room"), 1), &estimate));
  EXPECT_TRUE(server->process().running());
}

TEST_F(ServerFault, ReadOnlyDataDirFailsThePutClearlyAndTheServerKeepsServing) {
  // chmod does not stop root (CAP_DAC_OVERRIDE), so as root the server child drops
  // to nobody (65534) first; the directory is root's and mode 0555 either way.
  // (No root-proof read-only mount is available without CAP_SYS_ADMIN.)
  const fs::path data = dir_ / "maps";
  {
    std::unique_ptr<ServerProcess> writer = start({"--data-dir", data.string()});
    ASSERT_NE(writer, nullptr);
    ASSERT_TRUE(put_map(*writer, testing::room_map("room")).ok());
  }
  fs::permissions(data, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                            fs::perms::group_exec | fs::perms::others_read |
                            fs::perms::others_exec);
  ChildOptions child;
  if (::geteuid() == 0) {
    child.run_as_uid = 65534;
    child.run_as_gid = 65534;
    fs::permissions(dir_, fs::perms::others_read | fs::perms::others_exec, fs::perm_options::add);
  }
  const fs::path log = dir_ / "readonly.log";
  Result<std::unique_ptr<ServerProcess>> started =
      ServerProcess::start({"--data-dir", data.string()}, log, child);
  if (!started.ok() && ::geteuid() == 0 &&
      started.error().find("exit code " + std::to_string(testing::kChildSetupFailed)) !=
          std::string::npos) {
    GTEST_SKIP() << "running as root and cannot drop to uid 65534, so no directory is "
                    "read-only to the server: "
                 << started.error();
  }
  ASSERT_TRUE(started.ok()) << started.error();
  ServerProcess& server = **started;

  const grpc::Status failed = put_map(server, testing::room_map("other"));
  EXPECT_EQ(failed.error_code(), grpc::StatusCode::INTERNAL);
  EXPECT_NE(failed.error_message().find(data.string()), std::string::npos)
      << failed.error_message();
  EXPECT_NE(failed.error_message().find("Permission denied"), std::string::npos)
      << failed.error_message();
  report("read-only data dir Put: " + failed.error_message());

  std::vector<std::string> names;  // the stored map was loaded and is served
  ASSERT_TRUE(list_maps(server, &names).ok());
  EXPECT_EQ(names, std::vector<std::string>{"room"});
  RawStream stream(server.sessions());
  v1::PoseEstimate estimate;
  EXPECT_TRUE(
      stream.exchange(testing::localize_request(create_session(server, "room"), 1), &estimate));
  EXPECT_TRUE(server.process().running());
}

// The in-process version, with a hook that cancels the stream, is
// tests/client/test_session.cc (SessionTest.ReconnectsAfterABrokenStreamAndLosesNoMotion).
// Here the TCP connection itself is cut between the SDK and the real binary, so the
// server must notice the dead connection and detach before the SDK re-attaches.
TEST_F(ServerFault, NetworkCutSdkReconnectsAndTheComposedOdometryArrives) {
  std::unique_ptr<ServerProcess> server = start({});
  ASSERT_NE(server, nullptr);
  ASSERT_TRUE(put_map(*server, testing::room_map("room")).ok());
  Result<std::unique_ptr<LinkProxy>> proxy = LinkProxy::start(server->address());
  ASSERT_TRUE(proxy.ok()) << proxy.error();
  std::unique_ptr<client::Client> sdk = testing::make_client((*proxy)->address());
  ASSERT_NE(sdk, nullptr);
  client::StatusOr<std::unique_ptr<client::Session>> started = sdk->start_session(
      "room", client::SessionConfig().optimizer("odometry"), testing::fast_backoff_options());
  ASSERT_TRUE(started.ok()) << started.status().to_string();
  client::Session& session = **started;

  // The odometry localizer dead-reckons: the last pose is the composition of every
  // delta after the first (the first scan sits at the initial pose).
  std::vector<client::OdometryDelta> deltas;
  deltas.reserve(12);
  for (int i = 0; i < 12; ++i) {
    deltas.push_back({0.05 + 0.01 * i, 0.02 * std::sin(i), 0.1 * std::cos(i)});
  }
  deltas[0] = client::OdometryDelta{};
  client::Pose2 expected;
  for (size_t i = 1; i < deltas.size(); ++i) {
    expected = client::compose(expected, client::to_pose(deltas[i]));
  }
  for (size_t i = 0; i < 3; ++i) {
    ASSERT_TRUE(session.send(testing::sdk_scan(static_cast<double>(i)), deltas[i]).ok());
    ASSERT_TRUE(session.next_pose(std::chrono::seconds(30)).ok());
  }
  (*proxy)->cut();
  const auto cut_at = Clock::now();
  for (size_t i = 3; i < deltas.size(); ++i) {
    ASSERT_TRUE(session.send(testing::sdk_scan(static_cast<double>(i)), deltas[i]).ok());
  }
  const client::Status drained = session.drain(std::chrono::seconds(60));
  ASSERT_TRUE(drained.ok()) << drained.to_string();
  report("network cut: SDK reconnected and drained " + std::to_string(seconds_since(cut_at)) +
         " s after the cut; reconnects " + std::to_string(session.stats().reconnects) +
         ", TCP connections " + std::to_string((*proxy)->connections_accepted()));

  client::PoseEstimate last;
  for (auto e = session.next_pose(std::chrono::milliseconds(0)); e.ok();
       e = session.next_pose(std::chrono::milliseconds(0))) {
    last = *e;
  }
  EXPECT_EQ(last.sequence, deltas.size());
  EXPECT_NEAR(last.pose.x, expected.x, 1e-6);
  EXPECT_NEAR(last.pose.y, expected.y, 1e-6);
  EXPECT_NEAR(last.pose.theta, expected.theta, 1e-6);
  EXPECT_GE(session.stats().reconnects, 1U);
  EXPECT_GE((*proxy)->connections_accepted(), 2U);
  EXPECT_EQ(session.state(), client::SessionState::kConnected);
}

TEST_F(ServerFault, TlsAndTokenRejectEveryRpcButHealthAndTheTokenIsNeverLogged) {
  if (std::system("openssl version > /dev/null 2>&1") != 0) {
    GTEST_SKIP() << "the openssl command line tool is not installed";
  }
  const std::string command =
      "openssl req -x509 -newkey rsa:2048 -nodes -days 1 -subj /CN=localhost "
      "-addext subjectAltName=DNS:localhost,IP:127.0.0.1 -keyout " +
      (dir_ / "key.pem").string() + " -out " + (dir_ / "cert.pem").string() + " > /dev/null 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  std::random_device device;
  std::ostringstream token_text;
  token_text << "tok" << std::hex << device() << device() << device() << device();
  const std::string token = token_text.str();
  std::ofstream(dir_ / "token") << token << "\n";

  std::unique_ptr<ServerProcess> server =
      start({"--tls-cert", (dir_ / "cert.pem").string(), "--tls-key", (dir_ / "key.pem").string(),
             "--token-file", (dir_ / "token").string(), "--log-level", "trace"});
  ASSERT_NE(server, nullptr);
  std::ifstream cert_in(dir_ / "cert.pem");
  std::ostringstream cert;
  cert << cert_in.rdbuf();
  grpc::SslCredentialsOptions ssl;
  ssl.pem_root_certs = cert.str();
  grpc::ChannelArguments args;
  args.SetSslTargetNameOverride("localhost");
  auto channel = grpc::CreateCustomChannel(server->address(), grpc::SslCredentials(ssl), args);
  auto maps = v1::MapService::NewStub(channel);
  auto sessions = v1::SessionService::NewStub(channel);

  // authorization: none, a wrong token, the right one.
  const auto call = [&](const std::string& authorization, auto rpc) {
    grpc::ClientContext context;
    context.set_deadline(deadline_in(30));
    if (!authorization.empty()) context.AddMetadata("authorization", authorization);
    return rpc(&context);
  };
  const std::string good = "Bearer " + token;
  const std::string id(32, 'a');
  const std::vector<std::pair<std::string, std::function<grpc::Status(grpc::ClientContext*)>>>
      rpcs = {
          {"PutMap",
           [&](grpc::ClientContext* c) {
             v1::PutMapRequest r;
             *r.mutable_map() = testing::room_map("room");
             v1::PutMapResponse out;
             return maps->PutMap(c, r, &out);
           }},
          {"GetMap",
           [&](grpc::ClientContext* c) {
             v1::GetMapRequest r;
             r.set_name("room");
             v1::GetMapResponse out;
             return maps->GetMap(c, r, &out);
           }},
          {"ListMaps",
           [&](grpc::ClientContext* c) {
             v1::ListMapsResponse out;
             return maps->ListMaps(c, {}, &out);
           }},
          {"CreateSession",
           [&](grpc::ClientContext* c) {
             v1::CreateSessionRequest r;
             r.set_map_name("room");
             *r.mutable_config() = odometry_config();
             v1::CreateSessionResponse out;
             return sessions->CreateSession(c, r, &out);
           }},
          {"GetSession",
           [&](grpc::ClientContext* c) {
             v1::GetSessionRequest r;
             r.set_id(id);
             v1::GetSessionResponse out;
             return sessions->GetSession(c, r, &out);
           }},
          {"ListSessions",
           [&](grpc::ClientContext* c) {
             v1::ListSessionsResponse out;
             return sessions->ListSessions(c, {}, &out);
           }},
          {"CloseSession",
           [&](grpc::ClientContext* c) {
             v1::CloseSessionRequest r;
             r.set_id(id);
             v1::CloseSessionResponse out;
             return sessions->CloseSession(c, r, &out);
           }},
          {"LocalizeOnce",
           [&](grpc::ClientContext* c) {
             v1::LocalizeOnceRequest r;
             r.set_map_name("room");
             *r.mutable_config() = odometry_config();
             *r.mutable_first() = testing::simple_scan();
             *r.mutable_second() = testing::simple_scan();
             v1::LocalizeOnceResponse out;
             return sessions->LocalizeOnce(c, r, &out);
           }},
          {"Localize",
           [&](grpc::ClientContext* c) {
             auto stream = sessions->Localize(c);
             stream->Write(testing::localize_request(id, 1));
             stream->WritesDone();
             v1::PoseEstimate estimate;
             while (stream->Read(&estimate)) {
             }
             return stream->Finish();
           }},
          {"DeleteMap",
           [&](grpc::ClientContext* c) {
             v1::DeleteMapRequest r;
             r.set_name("room");
             v1::DeleteMapResponse out;
             return maps->DeleteMap(c, r, &out);
           }},
      };
  for (const auto& [name, rpc] : rpcs) {
    for (const std::string& bad : {std::string(), "Bearer " + token + "x", token}) {
      const grpc::Status denied = call(bad, rpc);
      EXPECT_EQ(denied.error_code(), grpc::StatusCode::UNAUTHENTICATED)
          << name << " with authorization '" << bad << "': " << denied.error_message();
      EXPECT_EQ(denied.error_message().find(token), std::string::npos) << name;
    }
  }
  grpc::Status health;
  EXPECT_EQ(testing::health_check(channel, &health), 1) << health.error_message();

  // With the token every RPC works (creating the map and session they need first).
  ASSERT_TRUE(call(good, rpcs[0].second).ok());  // PutMap
  grpc::ClientContext create_context;
  create_context.AddMetadata("authorization", good);
  v1::CreateSessionRequest create;
  create.set_map_name("room");
  *create.mutable_config() = odometry_config();
  v1::CreateSessionResponse created;
  ASSERT_TRUE(sessions->CreateSession(&create_context, create, &created).ok());
  {
    grpc::ClientContext context;
    context.AddMetadata("authorization", good);
    auto stream = sessions->Localize(&context);
    v1::PoseEstimate estimate;
    EXPECT_TRUE(stream->Write(testing::localize_request(created.session().id(), 1)));
    EXPECT_TRUE(stream->Read(&estimate));
    stream->WritesDone();
    EXPECT_TRUE(stream->Finish().ok());
  }
  for (size_t i = 1; i < 3; ++i) EXPECT_TRUE(call(good, rpcs[i].second).ok()) << rpcs[i].first;
  EXPECT_TRUE(call(good, rpcs[7].second).ok()) << "LocalizeOnce";

  ASSERT_TRUE(server->process().send_signal(SIGTERM));
  const std::optional<testing::ExitStatus> exit =
      server->process().wait_for_exit(std::chrono::seconds(10));
  ASSERT_TRUE(exit.has_value());
  EXPECT_TRUE(exit->exited && exit->code == 0) << exit->to_string();
  const std::string output = server->process().output();
  EXPECT_NE(output.find("auth=true"), std::string::npos) << output;
  EXPECT_EQ(output.find(token), std::string::npos) << "the token is in the server's log";
  report("TLS + token: 10 RPCs x 3 bad credentials all UNAUTHENTICATED; token absent from " +
         std::to_string(output.size()) + " bytes of trace-level server output");
}

}  // namespace
}  // namespace psoloc
