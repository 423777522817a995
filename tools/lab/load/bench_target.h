#pragma once

// BenchTarget: the server a network benchmark talks to, either one started in this
// process on 127.0.0.1:0 (the default) or an external one given by --server, with
// the map (the bundled workspace unless a bench gives another, e.g. --map) uploaded
// as `map_name()`.

#include <memory>
#include <string>

#include "core/common/result.h"
#include "core/map/map.h"
#include "psoloc/client/client.h"

namespace psoloc {

class PsolocServer;

inline constexpr const char* kBenchMapName = "psoloc-bench-workspace";

struct InProcessServerParams {
  size_t max_sessions = 1024;  // the bench's own limit, not the server default (64)
  int threads = 0;             // worker pool; 0 = one per core
  bool quiet = true;           // spdlog at warn while it runs (no per-session lines)
};

class BenchTarget {
 public:
  // Starts a server in this process and connects a client to it; uploads `map`.
  static Result<std::unique_ptr<BenchTarget>> start_in_process(const InProcessServerParams& params,
                                                               const Map& map);
  // Uses an external server through `client`; uploads `map`.
  static Result<std::unique_ptr<BenchTarget>> attach(std::unique_ptr<client::Client> client,
                                                     const Map& map);
  ~BenchTarget();  // shuts an in-process server down
  BenchTarget(const BenchTarget&) = delete;
  BenchTarget& operator=(const BenchTarget&) = delete;

  client::Client& client() { return *client_; }
  const std::string& address() const { return address_; }
  const std::string& map_name() const { return map_name_; }
  bool in_process() const { return server_ != nullptr; }
  // The in-process server's worker threads (0 when external).
  int server_threads() const { return server_threads_; }

 private:
  BenchTarget() = default;
  Status upload_map(const Map& map);

  std::unique_ptr<PsolocServer> server_;
  std::unique_ptr<client::Client> client_;
  std::string address_;
  std::string map_name_ = kBenchMapName;
  int server_threads_ = 0;
  int previous_log_level_ = -1;  // spdlog level to restore, -1 = untouched
};

}  // namespace psoloc
