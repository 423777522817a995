#pragma once

// run_link_bench: `psoloc-lab bench link`. One simulated robot streams its scans at
// 6.25 Hz through the client SDK to a server, over a LinkProxy that plays a robot's
// Wi-Fi link as the paper offloads over one: first a clean stretch (the baseline
// latency), then a delay with jitter on every chunk and, on that link, a schedule of
// faults: stalls (nothing moves for 0.5-3 s) and drop-outs (every connection cut,
// and the link dead for a while after). It measures what a robot depends on: how
// many estimates arrive, their latency (send() to pose callback), and per fault the
// time until estimates flow again, whether the session resumed without a new global
// search, and whether the odometry of the outage was kept (the first verified pose
// after the fault agrees with the last one before it composed with every odometry
// delta sent in between).

#include <cstdint>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/localize/localizer_config.h"
#include "psoloc/client/client.h"
#include "tools/lab/link/link_proxy.h"
#include "tools/lab/load/latency_stats.h"

namespace psoloc {

struct LinkFault {
  enum class Kind {
    kStall,    // bytes are held for duration_s, the connection stays open
    kDropOut,  // every connection is cut, and nothing moves for duration_s after
  };
  Kind kind = Kind::kStall;
  double at_s = 0.0;        // from the start of the run
  double duration_s = 0.0;  // > 0
};

std::string to_string(LinkFault::Kind kind);

// Latencies of scans sent this close to a fault belong to the fault, not to the
// steady delayed link: a scan sent just before a stall waits the stall out.
inline constexpr double kLinkFaultMarginBeforeS = 1.0;
inline constexpr double kLinkFaultMarginAfterS = 3.0;

struct LinkBenchParams {
  uint64_t seed = 1;              // robot log, localizer and jitter
  std::string map_name;           // the bundled workspace on the server
  LocalizerConfig config;         // its seed is replaced by `seed`
  double period_s = 0.16;         // 6.25 Hz, the paper's LIDAR rate
  double clean_s = 10.0;          // the baseline stretch: no delay
  double run_s = 80.0;            // whole run, clean stretch included
  LinkDelay delay{20.0, 15.0};    // after the clean stretch
  std::vector<LinkFault> faults;  // at_s > clean_s, in time order, not overlapping
  double drain_timeout_s = 30.0;  // after the last scan, for the last estimates
};

// The full and the quick schedules of `psoloc-lab bench link` (stalls of 0.5, 1 and
// 3 s, a cut, a 2 s drop-out; the quick one shorter).
LinkBenchParams default_link_schedule(bool quick);

struct FaultOutcome {
  LinkFault fault;
  size_t scans_sent = 0;             // send() calls between the fault's start and end
  double recover_s = -1.0;           // fault end to the next estimate received; -1: none came
  bool resumed_localized = false;    // that estimate (or the first after it with a pose) LOCALIZED
  bool global_search_after = false;  // a NEED_MORE_DATA after the fault: the session restarted
  // |first verified pose after the fault - (last verified pose before it composed
  // with every odometry delta sent in between)|: small when no motion was lost.
  double odometry_gap_m = -1.0;  // -1: no verified pose on one side
  // Session::pose_at() sampled at every scan from the fault's start to the next
  // estimate after it: it kept extrapolating (a pose at every sample) and how old
  // its verified pose got.
  bool pose_at_throughout = false;
  double max_pose_age_s = -1.0;
};

struct LinkBenchReport {
  size_t scans_sent = 0;
  size_t estimates = 0;         // received
  uint64_t coalesced = 0;       // SDK: scans never sent, their odometry composed into a later one
  uint64_t reconnects = 0;      // SDK: streams opened after the first
  uint64_t server_dropped = 0;  // scans the server coalesced (sum of estimates' `dropped`)
  size_t localized = 0;
  LatencySummary clean;     // estimates for scans sent in the clean stretch
  LatencySummary impaired;  // for scans sent on the delayed link outside any fault
  LatencySummary all;
  std::vector<FaultOutcome> faults;
  double wall_s = 0.0;
};

// Runs the schedule against `server_address` (the proxy goes in front of it) and
// `map_name` on it. Fails naming the step that failed.
Result<LinkBenchReport> run_link_bench(const std::string& server_address,
                                       const LinkBenchParams& params);

}  // namespace psoloc
