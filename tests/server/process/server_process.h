#pragma once

// ServerProcess: the real psoloc-server binary as a child process on 127.0.0.1:0,
// for the process-level fault tests. It waits for the "psoloc-server ready on
// HOST:PORT" line to learn the port, and gives stubs on an insecure channel.

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <future>
#include <memory>
#include <string>
#include <vector>

#include <grpcpp/grpcpp.h>

#include "psoloc/v1/map_service.grpc.pb.h"
#include "psoloc/v1/session_service.grpc.pb.h"
#include "tests/server/health_check.h"
#include "tests/support/child_process.h"
#include "tests/support/source_dir.h"

namespace psoloc::testing {

inline constexpr const char* kReadyLine = "psoloc-server ready on ";

// <build dir>/<relative> (tests/support/source_dir.h).
inline std::filesystem::path built_binary(const std::string& relative) {
  return build_dir() / relative;
}

inline std::filesystem::path server_binary() { return built_binary("bin/psoloc-server"); }

class ServerProcess {
 public:
  // Starts psoloc-server with `flags` (plus --listen 127.0.0.1:0 unless given) and
  // waits up to 30 s for its ready line. `child` supplies rlimits / uid; its argv
  // and output_file are filled in here.
  static Result<std::unique_ptr<ServerProcess>> start(const std::vector<std::string>& flags,
                                                      const std::filesystem::path& output_file,
                                                      ChildOptions child = {}) {
    child.argv = {server_binary().string()};
    bool has_listen = false;
    for (const std::string& flag : flags) has_listen = has_listen || flag == "--listen";
    if (!has_listen) child.argv.insert(child.argv.end(), {"--listen", "127.0.0.1:0"});
    child.argv.insert(child.argv.end(), flags.begin(), flags.end());
    child.output_file = output_file;
    Result<std::unique_ptr<ChildProcess>> process = ChildProcess::spawn(child);
    if (!process.ok()) return make_error(process.error());
    std::unique_ptr<ServerProcess> server(new ServerProcess(std::move(process).value()));
    const std::optional<std::string> ready =
        server->process_->wait_for_line(kReadyLine, std::chrono::seconds(30));
    if (!ready.has_value()) {
      const std::optional<ExitStatus> exit = server->process_->wait_for_exit({});
      return make_error("psoloc-server did not get ready (" +
                        (exit.has_value() ? exit->to_string() : std::string("still running")) +
                        "); its output:\n" + server->process_->output());
    }
    server->address_ = ready->substr(ready->find(kReadyLine) + std::string(kReadyLine).size());
    grpc::ChannelArguments args;
    args.SetMaxReceiveMessageSize(-1);  // the fault tests Get maps of many MB
    args.SetMaxSendMessageSize(-1);
    server->channel_ =
        grpc::CreateCustomChannel(server->address_, grpc::InsecureChannelCredentials(), args);
    server->maps_ = v1::MapService::NewStub(server->channel_);
    server->sessions_ = v1::SessionService::NewStub(server->channel_);
    return server;
  }

  ChildProcess& process() { return *process_; }
  const std::string& address() const { return address_; }
  std::shared_ptr<grpc::Channel> channel() { return channel_; }
  v1::MapService::Stub& maps() { return *maps_; }
  v1::SessionService::Stub& sessions() { return *sessions_; }

 private:
  explicit ServerProcess(std::unique_ptr<ChildProcess> process) : process_(std::move(process)) {}

  std::unique_ptr<ChildProcess> process_;
  std::string address_;
  std::shared_ptr<grpc::Channel> channel_;
  std::unique_ptr<v1::MapService::Stub> maps_;
  std::unique_ptr<v1::SessionService::Stub> sessions_;
};

// A deadline `seconds` from now, for calls that must not hang a test.
inline std::chrono::system_clock::time_point deadline_in(double seconds) {
  return std::chrono::system_clock::now() +
         std::chrono::duration_cast<std::chrono::system_clock::duration>(
             std::chrono::duration<double>(seconds));
}

}  // namespace psoloc::testing
