#pragma once

// Reconnect backoff of a streaming Session: exponential, capped, and bounded in
// attempts. Deterministic (no jitter) so tests and logs are reproducible.

#include <chrono>

#include "psoloc/client/status.h"

namespace psoloc::client {

struct BackoffPolicy {
  std::chrono::milliseconds initial_delay{100};  // before the first reconnect attempt
  double multiplier = 2.0;                       // delay growth per failed attempt, >= 1
  // Cap on one delay: a robot resumes within about this long of its server's return
  // (a retry a second costs a down server nothing).
  std::chrono::milliseconds max_delay{1000};
  // Consecutive failed reconnect attempts before the session goes kFailed; the count
  // restarts once a stream delivers an estimate. 0 = retry forever. 30 attempts at
  // these delays: ~28 s of patience (what 10 attempts gave with the earlier 5 s cap).
  int max_attempts = 30;
};

// The delay before reconnect attempt `attempt` (0-based): initial * multiplier^attempt,
// capped at max_delay.
std::chrono::milliseconds backoff_delay(const BackoffPolicy& policy, int attempt);

// Checks ranges; the message names the field, e.g. "backoff.multiplier is 0.5, must be >= 1".
Status validate(const BackoffPolicy& policy);

}  // namespace psoloc::client
