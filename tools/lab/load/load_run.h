#pragma once

// run_load: N simulated robots stream open-loop against one server through the
// client SDK (`psoloc-lab bench load` and `bench soak`). Each robot is one SDK Session
// on its own pre-generated RobotLog. One driver thread walks the SendSchedule and
// calls Session::send() at each robot's fixed times, never waiting for answers, so
// a server that falls behind must coalesce. Receipt times come from the SDK's pose
// callback; every time is std::chrono::steady_clock.
//
// Accounting, per robot, once the schedule has ended and the answers are in:
//   sent = answered + dropped (reported in estimates) + coalesced (by the SDK) + lost
// and `lost` must be 0. GetSession's counters are cross-checked against it.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "psoloc/client/client.h"
#include "psoloc/v1/session_service.pb.h"
#include "tools/lab/load/latency_stats.h"
#include "tools/lab/load/robot_log.h"

namespace psoloc {

struct LoadRunParams {
  size_t sessions = 10;      // robots streaming at once
  double hz = 6.25;          // scans per second per robot (paper: 6.25)
  double duration_s = 10.0;  // s of streaming
  double warmup_s = 2.0;     // s at the start left out of the latency percentiles
  uint64_t seed = 1;         // robot i: log seed and session seed seed + i
  std::string map_name;      // already on the server: the bundled workspace or --map
  // The scans every robot replays, each from its own offset (--log); null: each robot
  // drives its own simulated loop of the bundled workspace.
  std::shared_ptr<const RobotTrack> track;
  client::SessionConfig config;    // its seed is replaced per robot
  double answer_timeout_s = 30.0;  // s to wait for the last answers after the schedule
  double monitor_period_s = 0.0;   // s between monitor calls; 0 = none
};

// Live totals, for the monitor (soak RSS samples, progress lines).
struct LoadProgress {
  double elapsed_s = 0.0;  // since the schedule started
  uint64_t sent = 0;
  uint64_t answered = 0;
  uint64_t dropped = 0;  // reported in estimates so far
};
// Called on a monitor thread every monitor_period_s while streaming, and once more
// when the answers are in.
using LoadMonitor = std::function<void(const LoadProgress&)>;

struct RobotTally {
  std::string session_id;
  uint64_t sent = 0;       // Session::send() calls that succeeded
  uint64_t answered = 0;   // estimates received
  uint64_t dropped = 0;    // sum of the estimates' `dropped`
  uint64_t coalesced = 0;  // SDK-side coalescing (SessionStats)
  uint64_t lost = 0;       // sent - answered - dropped - coalesced, when >= 0
  uint64_t reconnects = 0;
  uint64_t localized = 0;  // estimates with status LOCALIZED
  // GetSession counters at the end.
  uint64_t server_scans = 0;
  uint64_t server_answered = 0;
  uint64_t server_dropped = 0;
  bool counters_match = false;  // server_* agree with the client-side tally
};

struct LoadReport {
  size_t sessions = 0;
  double hz = 0.0;
  double duration_s = 0.0;
  double warmup_s = 0.0;
  uint64_t sent = 0;
  uint64_t answered = 0;
  uint64_t dropped = 0;    // server coalescing, as reported in estimates
  uint64_t coalesced = 0;  // SDK coalescing
  uint64_t lost = 0;       // unanswered and not reported as dropped: must be 0
  uint64_t localized = 0;
  uint64_t counter_mismatches = 0;  // robots whose GetSession counters disagree
  LatencySummary latency;           // scan sent -> pose received, after warm-up
  LatencySummary server_compute;    // estimates' compute_ms, after warm-up
  double max_send_lag_ms = 0.0;     // worst lateness of the driver against the schedule
  uint64_t late_sends = 0;          // sends more than 5 ms behind schedule
  double stream_wall_s = 0.0;       // schedule start to last answer
  std::vector<std::string> errors;  // send errors, failed sessions, timeouts (first 20)
  uint64_t error_count = 0;
  std::vector<RobotTally> robots;

  // p99 within the limit, no drops, nothing lost, no errors, counters agree.
  bool sustained(double p99_limit_ms) const;
};

// Creates the robots' sessions, streams, waits for the answers, reads the
// counters and closes the sessions. Fails (naming the parameter or the call) only
// when the run cannot start; problems during the run land in LoadReport::errors.
Result<LoadReport> run_load(client::Client& client, const LoadRunParams& params,
                            const LoadMonitor& monitor = {});

// One line: "40 sessions @ 6.25 Hz: sent 2000, answered 2000, dropped 0, ...".
std::string summary_line(const LoadReport& report);

}  // namespace psoloc
