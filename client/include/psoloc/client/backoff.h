#pragma once

// Reconnect backoff of a streaming Session: exponential, capped, and bounded in
// attempts. Deterministic (no jitter) so tests and logs are reproducible.

#include <chrono>

#include "psoloc/client/status.h"

namespace psoloc::client {

struct BackoffPolicy {
  std::chrono::milliseconds initial_delay{100};  // before the first reconnect attempt
  double multiplier = 2.0;                       // delay growth per failed attempt, >= 1
  std::chrono::milliseconds max_delay{5000};     // cap on one delay
  // Consecutive failed reconnect attempts before the session goes kFailed; the count
  // restarts once a stream delivers an estimate. 0 = retry forever.
  int max_attempts = 10;
};

// The delay before reconnect attempt `attempt` (0-based): initial * multiplier^attempt,
// capped at max_delay.
std::chrono::milliseconds backoff_delay(const BackoffPolicy& policy, int attempt);

// Checks ranges; the message names the field, e.g. "backoff.multiplier is 0.5, must be >= 1".
Status validate(const BackoffPolicy& policy);

}  // namespace psoloc::client
