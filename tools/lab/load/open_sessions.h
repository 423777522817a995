#pragma once

// run_open_sessions: what open sessions cost a server (`psoloc-lab bench sessions`,
// issue 11): CreateSession N times on one map with one config, without streaming,
// timing each call and reading the server's RSS after it, then closing them all.
// The first call prepares the map (the distance field, the search space); the
// others reuse it, so its time is reported apart.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "psoloc/client/client.h"
#include "psoloc/v1/session_service.pb.h"
#include "tools/lab/load/latency_stats.h"

namespace psoloc {

struct OpenSessionsParams {
  size_t sessions = 100;
  std::string map_name;          // already on the server
  client::SessionConfig config;  // its seed is replaced per session (seed + i)
  uint64_t seed = 1;
  // The server's RSS in KiB (fails when it cannot be read); empty: not measured.
  std::function<Result<uint64_t>()> read_rss_kib;
};

struct OpenSessionsReport {
  size_t sessions = 0;
  double first_create_ms = 0.0;  // prepares the map unless something else did
  LatencySummary create;         // CreateSession 2..N
  uint64_t rss_before_kib = 0;   // with the map stored, no session
  uint64_t rss_after_first_kib = 0;
  uint64_t rss_after_all_kib = 0;
  bool rss_measured = false;

  // (after_all - after_first) / (sessions - 1): what one more session costs, KiB.
  double rss_per_session_kib() const;
};

// Fails naming the call when a session cannot be created (all created are closed).
Result<OpenSessionsReport> run_open_sessions(client::Client& client,
                                             const OpenSessionsParams& params);

// "100 sessions: first CreateSession 812.3 ms; the others p50 3.1 ms ...; RSS ...".
std::string summary_line(const OpenSessionsReport& report);

}  // namespace psoloc
