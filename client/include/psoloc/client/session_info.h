#pragma once

// What the server says about a session (SessionService Get/List/Create/Close), and
// the result of a one-shot LocalizeOnce.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "psoloc/client/session_config.h"
#include "psoloc/client/types.h"

namespace psoloc::client {

enum class ServerSessionState {
  kUnspecified,
  kOpen,       // waiting for a Localize stream
  kStreaming,  // a Localize stream is attached
};

std::string_view to_string(ServerSessionState state);

struct SessionCounters {
  uint64_t scans = 0;       // scans received
  uint64_t answered = 0;    // estimates sent
  uint64_t dropped = 0;     // scans coalesced away by backpressure
  uint64_t rejected = 0;    // scans refused (estimates with status kRejected)
  uint64_t repeats = 0;     // ALM reruns in total
  uint64_t unverified = 0;  // estimates with status kUnverified
  uint64_t localized = 0;   // estimates with status kLocalized
  double compute_ms = 0.0;  // total compute time
};

struct SessionInfo {
  std::string id;
  std::string map_name;
  SessionConfig config;  // as the server resolved it: the closest preset plus overrides
  ServerSessionState state = ServerSessionState::kUnspecified;
  SessionCounters counters;
  double idle_seconds = 0.0;
  LocalizationStatus last_status = LocalizationStatus::kUnspecified;  // none yet: kUnspecified
  std::optional<Pose2> last_pose;                                     // map frame
};

// Client::localize_once: both poses of an Algorithm 4 pair.
struct LocalizeOnceResult {
  LocalizationStatus status = LocalizationStatus::kUnspecified;  // kLocalized: pair verified
  Pose2 first_pose;                                              // map frame
  Pose2 second_pose;                                             // map frame
  double fitness_m = 0.0;                                        // of the second scan
  uint32_t repeats = 0;
  uint64_t evaluations = 0;
  double compute_ms = 0.0;
};

}  // namespace psoloc::client
