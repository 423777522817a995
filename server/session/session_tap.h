#pragma once

// SessionTap: a read-only view of one session's activity for whoever watches the
// server besides the robot (the operator's web view and the metrics, server/http).
// A session calls its tap where it updates its own counters.
//
// Every call runs on the localization path (the submitting gRPC thread, or the
// session's strand; scan_received and scan_dropped with the session's mutex held), so
// a tap only records and returns: it never blocks, never waits for a viewer and never
// calls back into the session. A slow viewer loses messages, not the robot.

#include <memory>
#include <string>

#include "core/localize/localizer_config.h"
#include "core/scan/scan.h"
#include "server/session/estimate_sink.h"

namespace psoloc {

// One estimate as the session computed it, with the scan it answers.
struct ObservedEstimate {
  Estimate estimate;
  Scan scan;                // robot frame, as received (for its endpoints in the map frame)
  double latency_ms = 0.0;  // from the scan's receipt to its estimate: queueing + compute
};

class SessionTap {
 public:
  virtual ~SessionTap() = default;
  virtual void scan_received() = 0;  // a scan was queued (a refused one too)
  // A scan was answered with kRejected (its fields broke the scan rules); it is not
  // localized, so no estimate_ready() follows for it.
  virtual void scan_rejected() = 0;
  // A scan coalesced away, or an estimate no stream received (the counters' `dropped`).
  virtual void scan_dropped() = 0;
  virtual void estimate_answered() = 0;  // the stream took an estimate
  virtual void estimate_ready(std::shared_ptr<const ObservedEstimate> estimate) = 0;
  virtual void closed() = 0;  // once, when the session ends
};

// Makes the tap of each new session (SessionManagerOptions::observer).
class SessionObserver {
 public:
  virtual ~SessionObserver() = default;
  virtual std::shared_ptr<SessionTap> open(const std::string& session_id,
                                           const std::string& map_name,
                                           const LocalizerConfig& config) = 0;
};

}  // namespace psoloc
