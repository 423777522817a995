#pragma once

// Test support for the server tests: small maps and scans, fake localizers (one
// that dead-reckons and can be held at a gate, so backpressure is deterministic),
// and an in-process PsolocServer on port 0 with generated stubs.

#include <gtest/gtest.h>

#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <grpcpp/grpcpp.h>

#include "core/localize/localizer.h"
#include "psoloc/v1/map_service.grpc.pb.h"
#include "psoloc/v1/session_service.grpc.pb.h"
#include "server/psoloc_server.h"
#include "tests/support/proto_messages.h"

namespace psoloc::testing {

// Lets a test hold computations: process() waits until the test grants a permit.
class Gate {
 public:
  explicit Gate(int permits) : permits_(permits) {}
  void pass() {
    std::unique_lock<std::mutex> lock(mutex_);
    ++waiting_;
    changed_.notify_all();
    changed_.wait(lock, [&] { return permits_ > 0 || open_; });
    if (!open_) --permits_;
    --waiting_;
  }
  void release(int n) {
    std::lock_guard<std::mutex> lock(mutex_);
    permits_ += n;
    changed_.notify_all();
  }
  void open() {
    std::lock_guard<std::mutex> lock(mutex_);
    open_ = true;
    changed_.notify_all();
  }
  bool wait_for_waiters(int n) {
    std::unique_lock<std::mutex> lock(mutex_);
    return changed_.wait_for(lock, std::chrono::seconds(20), [&] { return waiting_ >= n; });
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  int permits_;
  int waiting_ = 0;
  bool open_ = false;
};

// What a FakeLocalizer saw: each process() call's timestamp and odometry delta.
struct FakeLog {
  std::mutex mutex;
  std::vector<double> timestamps;
  std::vector<Pose2> deltas;
  int instances = 0;
  int destroyed = 0;
};

// Dead reckoning from the origin; always kLocalized. Optionally waits at a gate.
class FakeLocalizer : public Localizer {
 public:
  FakeLocalizer(std::shared_ptr<FakeLog> log, std::shared_ptr<Gate> gate)
      : log_(std::move(log)), gate_(std::move(gate)) {
    std::lock_guard<std::mutex> lock(log_->mutex);
    ++log_->instances;
  }
  ~FakeLocalizer() override {
    std::lock_guard<std::mutex> lock(log_->mutex);
    ++log_->destroyed;
  }
  LocalizationResult process(const Scan& scan, const Pose2& delta) override {
    if (gate_ != nullptr) gate_->pass();
    {
      std::lock_guard<std::mutex> lock(log_->mutex);
      log_->timestamps.push_back(scan.timestamp_s);
      log_->deltas.push_back(delta);
    }
    pose_ = first_ ? Pose2() : pose_ * delta;
    first_ = false;
    LocalizationResult result;
    result.status = LocalizationStatus::kLocalized;
    result.has_pose = true;
    result.pose = pose_;
    result.fitness = 0.01;
    result.evaluations = 7;
    result.compute_ms = 1.0;
    return result;
  }
  void reset() override { first_ = true; }

 private:
  std::shared_ptr<FakeLog> log_;
  std::shared_ptr<Gate> gate_;
  Pose2 pose_;
  bool first_ = true;
};

inline LocalizerFactory fake_factory(const std::shared_ptr<FakeLog>& log,
                                     const std::shared_ptr<Gate>& gate = nullptr) {
  return [log, gate](const std::shared_ptr<const PreparedMap>& /*map*/,
                     const LocalizerConfig&) -> Result<std::unique_ptr<Localizer>> {
    return std::unique_ptr<Localizer>(new FakeLocalizer(log, gate));
  };
}

inline std::filesystem::path make_temp_dir(const std::string& tag) {
  std::random_device device;
  auto dir = std::filesystem::temp_directory_path() /
             ("psoloc-" + tag + "-" + std::to_string(device()) + std::to_string(device()));
  std::filesystem::create_directories(dir);
  return dir;
}

// Polls `condition` (what a test waits for, not a timing assertion); false after 20 s.
inline bool eventually(const std::function<bool()>& condition) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (std::chrono::steady_clock::now() < deadline) {
    if (condition()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return condition();
}

// An in-process server on 127.0.0.1:0 with stubs on an insecure channel.
class ServerHarness {
 public:
  explicit ServerHarness(ServerOptions options = {}) {
    options.listen = "127.0.0.1:0";
    if (options.threads == 0) options.threads = 2;
    Result<int> port = server_.start(options);
    if (!port.ok()) {
      error_ = port.error();
      return;
    }
    channel_ = grpc::CreateChannel(server_.address(), grpc::InsecureChannelCredentials());
    maps_ = v1::MapService::NewStub(channel_);
    sessions_ = v1::SessionService::NewStub(channel_);
  }

  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }
  PsolocServer& server() { return server_; }
  v1::MapService::Stub& maps() { return *maps_; }
  v1::SessionService::Stub& sessions() { return *sessions_; }
  std::shared_ptr<grpc::Channel> channel() { return channel_; }

  grpc::Status put_map(const v1::Map& map, v1::PutMapResponse* response = nullptr) {
    grpc::ClientContext context;
    v1::PutMapRequest request;
    *request.mutable_map() = map;
    v1::PutMapResponse ignored;
    return maps_->PutMap(&context, request, response != nullptr ? response : &ignored);
  }

  // Creates a session on `map_name`; returns its id or "" (status in *status).
  std::string create_session(const std::string& map_name, grpc::Status* status = nullptr,
                             const v1::SessionConfig& config = {}) {
    grpc::ClientContext context;
    v1::CreateSessionRequest request;
    request.set_map_name(map_name);
    *request.mutable_config() = config;
    v1::CreateSessionResponse response;
    grpc::Status s = sessions_->CreateSession(&context, request, &response);
    if (status != nullptr) *status = s;
    return s.ok() ? response.session().id() : std::string();
  }

  v1::SessionInfo get_session(const std::string& id, grpc::Status* status = nullptr) {
    grpc::ClientContext context;
    v1::GetSessionRequest request;
    request.set_id(id);
    v1::GetSessionResponse response;
    grpc::Status s = sessions_->GetSession(&context, request, &response);
    if (status != nullptr) *status = s;
    return response.session();
  }

 private:
  PsolocServer server_;
  std::string error_;
  std::shared_ptr<grpc::Channel> channel_;
  std::unique_ptr<v1::MapService::Stub> maps_;
  std::unique_ptr<v1::SessionService::Stub> sessions_;
};

inline v1::LocalizeRequest localize_request(const std::string& session_id, uint64_t sequence,
                                            double dx = 0.0, double dtheta = 0.0) {
  v1::LocalizeRequest request;
  request.set_session_id(session_id);
  request.set_sequence(sequence);
  request.set_timestamp(static_cast<double>(sequence));
  *request.mutable_scan() = simple_scan();
  request.mutable_odometry()->set_dx(dx);
  request.mutable_odometry()->set_dtheta(dtheta);
  return request;
}

}  // namespace psoloc::testing
