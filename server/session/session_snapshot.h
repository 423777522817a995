#pragma once

// SessionSnapshot: what a session reports about itself (GetSession, ListSessions,
// the operator's view), in plain core types. The session layer keeps these; the
// wire form (v1::SessionInfo) is made at the edge (server/handlers/session_convert.h).

#include <cstdint>
#include <optional>
#include <string>

#include "core/geometry/pose2.h"
#include "core/localize/localizer.h"
#include "core/localize/localizer_config.h"

namespace psoloc {

struct SessionCounters {
  uint64_t scans = 0;       // scans received
  uint64_t answered = 0;    // estimates sent
  uint64_t dropped = 0;     // scans coalesced away or estimates nobody received
  uint64_t repeats = 0;     // ALM reruns in total
  uint64_t unverified = 0;  // estimates with status kUnverified
  uint64_t localized = 0;   // estimates with status kLocalized
  double compute_ms = 0.0;  // total compute time, ms
  uint64_t rejected = 0;    // scans answered with kRejected
};

struct SessionSnapshot {
  std::string id;
  std::string map_name;
  LocalizerConfig config;
  bool streaming = false;  // a Localize stream is attached
  SessionCounters counters;
  double idle_seconds = 0.0;                      // s, 0 while a scan is in flight
  std::optional<LocalizationStatus> last_status;  // of the last estimate, if any
  std::optional<Pose2> last_pose;                 // map frame, the last estimate with a pose
};

}  // namespace psoloc
