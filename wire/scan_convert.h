#pragma once

// Scan <-> core Scan. from_proto checks the message with the scan rules the SDK and
// the core use too (rules/scan_rules.h): NaN and +-inf readings are legal (no return),
// a negative one is refused.

#include <string>

#include "core/common/result.h"
#include "core/scan/scan.h"
#include "psoloc/v1/types.pb.h"

namespace psoloc {

v1::Scan to_proto(const Scan& scan);  // the timestamp travels beside the scan

// Validates every field; errors name the path from `path`, e.g.
// "scan.lasers[1].ranges[7] is -1, must be >= 0 (...)", "scan has no lasers".
Result<Scan> from_proto(const v1::Scan& scan, double timestamp_s, const std::string& path = "scan");

// Beams over all lasers, for limit checks before converting.
size_t beam_count(const v1::Scan& scan);

}  // namespace psoloc
