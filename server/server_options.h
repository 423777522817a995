#pragma once

// ServerOptions: everything psoloc-server's flags set, so tests can start a server
// in-process (PsolocServer::start) with the same knobs.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>

#include "core/common/host_port.h"
#include "core/common/result.h"
#include "core/localize/localizer.h"
#include "core/localize/localizer_config.h"
#include "core/localize/prepared_map.h"
#include "server/http/http_options.h"

namespace psoloc {

// Limits on what one client may ask for; each is checked before the large
// allocation it guards (RESOURCE_EXHAUSTED).
struct ServerLimits {
  size_t max_sessions = 64;               // open sessions
  uint64_t max_map_cells = 50'000'000;    // grid width * height
  uint64_t max_map_segments = 1'000'000;  // walls of a wall map
  size_t max_beams_per_scan = 16'384;     // over all lasers
  int max_message_bytes = 64 << 20;       // bytes, gRPC receive limit
  uint32_t max_population = 10'000;       // optimizer.{pso,ga,geo}.population
  uint32_t max_iterations = 100'000;      // optimizer.iterations
  // LocalizeOnce calls admitted at once (queued or computing on the pool); more get
  // RESOURCE_EXHAUSTED, so scripts cannot starve the streaming sessions.
  size_t max_concurrent_localize_once = 4;
};

// Builds a localizer on a prepared map shared by every session on it
// (PreparedMapCache); the default is make_localizer.
using LocalizerFactory = std::function<Result<std::unique_ptr<Localizer>>(
    std::shared_ptr<const PreparedMap>, const LocalizerConfig&)>;

struct ServerOptions {
  // host:port (core/common/host_port.h); port 0 picks a free one, none means 50051.
  std::string listen = "127.0.0.1:" + std::to_string(kDefaultServerPort);
  std::filesystem::path data_dir;       // empty: maps in memory only
  std::filesystem::path tls_cert_file;  // PEM; with tls_key_file enables TLS
  std::filesystem::path tls_key_file;   // PEM
  std::string token;                    // bearer token; empty = no auth. Never logged.
  int threads = 0;                      // worker pool size; 0 = hardware_concurrency()
  double idle_timeout_s = 300.0;        // s; 0 = sessions never expire
  double shutdown_deadline_s = 5.0;     // s granted to in-flight calls at shutdown
  ServerLimits limits;
  // The operator's HTTP port (web view, JSON API, streams, /metrics); off unless
  // http.listen is set. It takes the token and TLS files above.
  HttpOptions http;
  // Builds session localizers; empty = make_localizer (tests inject slow fakes).
  LocalizerFactory localizer_factory;
};

}  // namespace psoloc
