#pragma once

// Core LocalizationResult -> PoseEstimate / LocalizeOnceResponse.

#include <cstdint>

#include "core/localize/localizer.h"
#include "psoloc/v1/session_service.pb.h"

namespace psoloc {

v1::LocalizationStatus to_proto(LocalizationStatus status);
LocalizationStatus from_proto(v1::LocalizationStatus status);  // UNSPECIFIED -> kNeedMoreData

// sequence / timestamp_s: the request this estimate answers; dropped: scans
// coalesced into it by backpressure.
v1::PoseEstimate to_proto(const LocalizationResult& result, uint64_t sequence, double timestamp_s,
                          uint32_t dropped);

// The inverse (for the client SDK and tests): the swarm is not carried; a
// covariance of other than 9 values reads as none.
LocalizationResult from_proto(const v1::PoseEstimate& estimate);

}  // namespace psoloc
