// Fuzzes parse_carmen_log. The first input byte picks the read options (so the
// FLASER range handling and max_scans are covered), the rest is the log text.
// Promises checked: never crash or throw; scans are numbered 0..n-1 with their
// 1-based line; every scan passes validate(); odometry_deltas has one entry per
// scan; errors carry a message.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "core/io/carmen_log.h"
#include "core/scan/scan.h"
#include "tests/fuzz/fuzz_check.h"

// NOLINTNEXTLINE(readability-identifier-naming): the name libFuzzer calls.
extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace psoloc;  // NOLINT(google-build-using-namespace)
  if (size == 0) return 0;
  CarmenReadOptions options;
  const uint8_t selector = data[0];
  if ((selector & 1) != 0) options.flaser_range_max_m = 0.5 * ((selector >> 1) & 0x7);
  if ((selector & 16) != 0) options.flaser_range_min_m = 0.25 * ((selector >> 5) & 0x1);
  if ((selector & 64) != 0) options.max_scans = 1 + ((selector >> 7) & 1);
  const std::string_view text(reinterpret_cast<const char*>(data + 1), size - 1);

  Result<CarmenLog> log = parse_carmen_log(text, "fuzz.clf", options);
  if (!log.ok()) {
    FUZZ_CHECK(!log.error().empty(), "empty error message");
    return 0;
  }
  if (options.max_scans > 0) FUZZ_CHECK(log->scans.size() <= options.max_scans, "max_scans");
  for (size_t i = 0; i < log->scans.size(); ++i) {
    const LogScan& s = log->scans[i];
    FUZZ_CHECK(s.index == i, "scan " + std::to_string(i) + " has index " + std::to_string(s.index));
    FUZZ_CHECK(s.line >= 1, "scan " + std::to_string(i) + " has no line");
    FUZZ_CHECK(s.scan.timestamp_s == s.timestamp_s, "scan timestamp differs");
    const Status valid = validate(s.scan);
    FUZZ_CHECK(valid.ok(), "scan " + std::to_string(i) + " fails validate(): " + valid.error());
  }
  FUZZ_CHECK(odometry_deltas(*log).size() == log->scans.size(), "odometry_deltas size");
  return 0;
}
