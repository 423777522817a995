#pragma once

// HttpOptions: psoloc-server's --http port (the operator's web view, JSON API,
// estimate streams and /metrics). Off unless `listen` is set. The bearer token and
// TLS files are the gRPC port's (ServerOptions), so both ports are protected alike.

#include <cstddef>
#include <cstdint>
#include <string>

namespace psoloc {

struct HttpOptions {
  std::string listen;  // host:port; empty = no HTTP; port 0 picks a free one
  // Limits, as on the gRPC side: every one guards memory or a thread.
  size_t max_connections = 128;        // open HTTP connections (viewers included)
  size_t max_viewers = 32;             // WebSocket estimate streams
  uint32_t max_header_bytes = 8192;    // request line + headers; more gets 431
  uint64_t max_body_bytes = 4096;      // only the login form has a body; more gets 413
  double request_timeout_s = 10.0;     // to receive a whole request (slow clients: 408)
  double write_timeout_s = 30.0;       // to send one response or stream message
  double keep_alive_timeout_s = 30.0;  // an idle keep-alive connection is closed after this
  double viewer_max_rate_hz = 20.0;    // estimate messages per viewer and second, at most
};

}  // namespace psoloc
