#include "wire/estimate_convert.h"

#include <google/protobuf/repeated_field.h>

#include "wire/pose_convert.h"

namespace psoloc {

v1::LocalizationStatus to_proto(LocalizationStatus status) {
  switch (status) {
    case LocalizationStatus::kNeedMoreData:
      return v1::STATUS_NEED_MORE_DATA;
    case LocalizationStatus::kLocalized:
      return v1::STATUS_LOCALIZED;
    case LocalizationStatus::kUnverified:
      return v1::STATUS_UNVERIFIED;
    case LocalizationStatus::kLost:
      return v1::STATUS_LOST;
    case LocalizationStatus::kAmbiguous:
      return v1::STATUS_AMBIGUOUS;
    case LocalizationStatus::kRejected:
      return v1::STATUS_REJECTED;
  }
  return v1::STATUS_UNSPECIFIED;
}

LocalizationStatus from_proto(v1::LocalizationStatus status) {
  switch (status) {
    case v1::STATUS_LOCALIZED:
      return LocalizationStatus::kLocalized;
    case v1::STATUS_UNVERIFIED:
      return LocalizationStatus::kUnverified;
    case v1::STATUS_LOST:
      return LocalizationStatus::kLost;
    case v1::STATUS_AMBIGUOUS:
      return LocalizationStatus::kAmbiguous;
    case v1::STATUS_REJECTED:
      return LocalizationStatus::kRejected;
    default:
      return LocalizationStatus::kNeedMoreData;
  }
}

v1::PoseEstimate to_proto(const LocalizationResult& result, uint64_t sequence, double timestamp_s,
                          uint32_t dropped) {
  v1::PoseEstimate out;
  out.set_sequence(sequence);
  out.set_timestamp(timestamp_s);
  out.set_status(to_proto(result.status));
  if (result.has_pose) *out.mutable_pose() = to_proto(result.pose);  // presence = has a pose
  out.set_fitness(result.fitness);
  out.set_repeats(result.repeats < 0 ? 0U : static_cast<uint32_t>(result.repeats));
  out.set_evaluations(result.evaluations < 0 ? 0U : static_cast<uint64_t>(result.evaluations));
  out.set_compute_ms(result.compute_ms);
  out.set_dropped(dropped);
  if (result.status == LocalizationStatus::kRejected) out.set_rejection(result.rejection);
  if (result.anchor.has_value()) {
    out.set_has_anchor(true);
    out.set_anchor_timestamp(result.anchor->timestamp_s);
    *out.mutable_anchor_pose() = to_proto(result.anchor->pose);
  }
  if (result.covariance.has_value()) to_proto(*result.covariance, out.mutable_covariance());
  out.mutable_hypotheses()->Reserve(static_cast<int>(result.hypotheses.size()));
  for (const PoseHypothesis& h : result.hypotheses) {
    v1::Hypothesis* wire = out.add_hypotheses();
    *wire->mutable_pose() = to_proto(h.pose);
    to_proto(h.covariance, wire->mutable_covariance());
    wire->set_evidence(h.evidence);
    wire->set_share(h.share);
  }
  return out;
}

}  // namespace psoloc
