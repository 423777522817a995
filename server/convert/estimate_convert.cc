#include "server/convert/estimate_convert.h"

#include <google/protobuf/descriptor.h>
#include <google/protobuf/repeated_field.h>
#include <optional>

#include "server/convert/pose_convert.h"

namespace psoloc {
namespace {

// Row-major, as PoseEstimate.covariance documents.
void to_proto(const PoseCovariance& c, google::protobuf::RepeatedField<double>* out) {
  out->Clear();
  out->Reserve(9);
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 3; ++col) out->AddAlreadyReserved(c(row, col));
  }
}

// Anything but 9 values is no covariance.
std::optional<PoseCovariance> from_proto(const google::protobuf::RepeatedField<double>& values) {
  if (values.size() != 9) return std::nullopt;
  PoseCovariance c;
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 3; ++col) c(row, col) = values.Get(row * 3 + col);
  }
  return c;
}

}  // namespace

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
  if (result.has_pose) {
    // In C++ has_pose() is the presence of `pose` (protoc gives the bool field 4 no
    // accessors, its name clashes); set field 4 by reflection for other languages.
    *out.mutable_pose() = to_proto(result.pose);
    const google::protobuf::FieldDescriptor* flag =
        v1::PoseEstimate::descriptor()->FindFieldByName("has_pose");
    if (flag != nullptr && flag->type() == google::protobuf::FieldDescriptor::TYPE_BOOL) {
      out.GetReflection()->SetBool(&out, flag, true);
    }
  }
  out.set_fitness(result.fitness);
  out.set_repeats(result.repeats < 0 ? 0U : static_cast<uint32_t>(result.repeats));
  out.set_evaluations(result.evaluations < 0 ? 0U : static_cast<uint64_t>(result.evaluations));
  out.set_compute_ms(result.compute_ms);
  out.set_dropped(dropped);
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

LocalizationResult from_proto(const v1::PoseEstimate& estimate) {
  LocalizationResult result;
  result.status = from_proto(estimate.status());
  result.has_pose = estimate.has_pose();
  result.pose = Pose2(estimate.pose().x(), estimate.pose().y(), estimate.pose().theta());
  result.fitness = estimate.fitness();
  result.repeats = static_cast<int>(estimate.repeats());
  result.evaluations = static_cast<int64_t>(estimate.evaluations());
  result.compute_ms = estimate.compute_ms();
  if (estimate.has_anchor()) {
    const v1::Pose2& a = estimate.anchor_pose();
    result.anchor = AnchorEstimate{estimate.anchor_timestamp(), Pose2(a.x(), a.y(), a.theta())};
  }
  result.covariance = from_proto(estimate.covariance());
  result.hypotheses.reserve(static_cast<size_t>(estimate.hypotheses_size()));
  for (const v1::Hypothesis& wire : estimate.hypotheses()) {
    PoseHypothesis h;
    h.pose = Pose2(wire.pose().x(), wire.pose().y(), wire.pose().theta());
    h.covariance = from_proto(wire.covariance()).value_or(PoseCovariance::Zero());
    h.evidence = wire.evidence();
    h.share = wire.share();
    result.hypotheses.push_back(h);
  }
  return result;
}

}  // namespace psoloc
