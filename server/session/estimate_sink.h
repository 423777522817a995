#pragma once

// EstimateSink: where a session sends its estimates, i.e. the attached Localize
// stream. Implemented by the stream's reactor (handlers/localize_reactor).

#include <cstdint>

#include <grpcpp/support/status.h>

#include "core/localize/localizer.h"

namespace psoloc {

struct Estimate {
  uint64_t sequence = 0;     // the request this answers
  double timestamp_s = 0.0;  // that request's timestamp
  LocalizationResult result;
  uint32_t dropped = 0;  // earlier scans coalesced into this one (or whose estimate was lost)
};

class EstimateSink {
 public:
  virtual ~EstimateSink() = default;
  // Starts sending one estimate. The session sends the next one only after
  // Session::delivered(). Returns false when the stream is already gone.
  virtual bool deliver(const Estimate& estimate) = 0;
  // Ends the stream with this status (the session closed or expired, the server stops).
  virtual void finish(const grpc::Status& status) = 0;
};

}  // namespace psoloc
