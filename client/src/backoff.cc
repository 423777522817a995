#include "psoloc/client/backoff.h"

#include <cmath>
#include <string>

namespace psoloc::client {

std::chrono::milliseconds backoff_delay(const BackoffPolicy& policy, int attempt) {
  const double initial_ms = static_cast<double>(policy.initial_delay.count());
  const double max_ms = static_cast<double>(policy.max_delay.count());
  // Grow in floating point and cap before converting, so large attempts cannot overflow.
  double delay_ms = initial_ms * std::pow(policy.multiplier, attempt < 0 ? 0 : attempt);
  if (!(delay_ms < max_ms)) delay_ms = max_ms;  // also catches inf / NaN
  if (delay_ms < 0.0) delay_ms = 0.0;
  return std::chrono::milliseconds(static_cast<int64_t>(delay_ms));
}

Status validate(const BackoffPolicy& policy) {
  if (policy.initial_delay.count() < 0) {
    return make_status(StatusCode::kInvalidArgument,
                       "backoff.initial_delay is " + std::to_string(policy.initial_delay.count()) +
                           " ms, must be >= 0");
  }
  if (!(policy.multiplier >= 1.0) || !std::isfinite(policy.multiplier)) {
    return make_status(
        StatusCode::kInvalidArgument,
        "backoff.multiplier is " + std::to_string(policy.multiplier) + ", must be finite and >= 1");
  }
  if (policy.max_delay < policy.initial_delay) {
    return make_status(StatusCode::kInvalidArgument,
                       "backoff.max_delay is " + std::to_string(policy.max_delay.count()) +
                           " ms, must be >= initial_delay (" +
                           std::to_string(policy.initial_delay.count()) + " ms)");
  }
  if (policy.max_attempts < 0) {
    return make_status(StatusCode::kInvalidArgument, "backoff.max_attempts is " +
                                                         std::to_string(policy.max_attempts) +
                                                         ", must be >= 0 (0 = retry forever)");
  }
  return Status::Ok();
}

}  // namespace psoloc::client
