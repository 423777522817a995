#pragma once

// Core LocalizationResult -> PoseEstimate. The way back is the SDK's
// (client/src/proto_convert.cc): nothing on the server reads an estimate.

#include <cstdint>

#include "core/localize/localizer.h"
#include "psoloc/v1/session_service.pb.h"

namespace psoloc {

v1::LocalizationStatus to_proto(LocalizationStatus status);
// For `psoloc session watch` (SessionInfo.last_status). UNSPECIFIED -> kNeedMoreData.
LocalizationStatus from_proto(v1::LocalizationStatus status);

// sequence / timestamp_s: the request this estimate answers; dropped: scans
// coalesced into it by backpressure.
v1::PoseEstimate to_proto(const LocalizationResult& result, uint64_t sequence, double timestamp_s,
                          uint32_t dropped);

}  // namespace psoloc
