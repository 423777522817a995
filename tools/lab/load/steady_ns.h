#pragma once

// A steady-clock instant as nanoseconds since the clock's epoch: the form in which
// the load benches pass send and receive times between threads (std::atomic<int64_t>).

#include <chrono>
#include <cstdint>

namespace psoloc {

inline int64_t to_ns(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(t.time_since_epoch()).count();
}

}  // namespace psoloc
