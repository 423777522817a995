#pragma once

// Scan (+ OdometryDelta) <-> core Scan (+ Pose2). On the wire a NaN range is
// rejected; +inf / -inf are legal and mean no return (REP 117).

#include <string>

#include "core/common/result.h"
#include "core/scan/scan.h"
#include "psoloc/v1/types.pb.h"

namespace psoloc {

v1::Scan to_proto(const Scan& scan);  // the timestamp travels beside the scan

// Validates every field; errors name the path from `path`, e.g.
// "scan.lasers[1].ranges[7] is NaN", "scan has no lasers".
Result<Scan> from_proto(const v1::Scan& scan, double timestamp_s, const std::string& path = "scan");

// Beams over all lasers, for limit checks before converting.
size_t beam_count(const v1::Scan& scan);

}  // namespace psoloc
