#pragma once

// run_latency_bench: `psoloc-lab bench latency`. One simulated robot's scans go through
// the core Localizer in this process (offline compute time) and then, in lockstep,
// through the client SDK to a server (end-to-end latency: Session::send() called to
// pose callback, steady clock). Same scans, same config, same seed, so both sides
// do the same work (the estimates are compared), and p50(latency) - p50(offline)
// is the cost of the network path. Target (issue 3): within 1 ms.

#include <cstdint>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/localize/localizer_config.h"
#include "psoloc/client/client.h"
#include "tools/lab/load/latency_stats.h"

namespace psoloc {

struct LatencyBenchParams {
  size_t scans = 200;              // scans of the simulated robot, each timed on both paths
  uint64_t seed = 1;               // robot log and localizer seed
  std::string map_name;            // the bundled workspace on the server
  LocalizerConfig config;          // its seed is replaced by `seed`
  double answer_timeout_s = 30.0;  // s to wait for one estimate
};

struct LatencyRow {
  size_t index = 0;
  double latency_ms = 0.0;         // send() to pose callback
  double offline_ms = 0.0;         // Localizer::process() in this process
  double server_compute_ms = 0.0;  // the estimate's compute_ms
  std::string status;              // the estimate's status
  bool same_as_offline = false;    // status and pose equal to the offline run's
};

struct LatencyBenchReport {
  LatencySummary latency;
  LatencySummary offline;
  LatencySummary server_compute;
  double p50_gap_ms = 0.0;  // latency.p50 - offline.p50
  size_t mismatches = 0;    // estimates that differ from the offline run
  std::vector<LatencyRow> rows;
};

Result<LatencyBenchReport> run_latency_bench(client::Client& client,
                                             const LatencyBenchParams& params);

}  // namespace psoloc
