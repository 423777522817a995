#include "client/src/proto_convert.h"

#include <optional>
#include <string>

#include <google/protobuf/repeated_field.h>

#include "rules/scan_rules.h"

namespace psoloc::client {
namespace {

void to_proto(const Pose2& pose, v1::Pose2* out) {
  out->set_x(pose.x);
  out->set_y(pose.y);
  out->set_theta(pose.theta);
}

Pose2 from_proto(const v1::Pose2& pose) { return {pose.x(), pose.y(), pose.theta()}; }

// Anything but 9 values is no covariance (PoseEstimate.covariance is 9 or empty).
std::optional<PoseCovariance> from_proto(const google::protobuf::RepeatedField<double>& values) {
  if (values.size() != 9) return std::nullopt;
  PoseCovariance c{};
  for (int i = 0; i < 9; ++i) c[static_cast<size_t>(i)] = values.Get(i);
  return c;
}

LocalizationStatus from_proto(v1::LocalizationStatus status) {
  switch (status) {
    case v1::STATUS_NEED_MORE_DATA:
      return LocalizationStatus::kNeedMoreData;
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
      return LocalizationStatus::kUnspecified;
  }
}

Status invalid(std::string message) {
  return make_status(StatusCode::kInvalidArgument, std::move(message));
}

}  // namespace

void to_proto(const Scan& scan, v1::Scan* out) {
  out->Clear();
  for (const Laser& laser : scan.lasers) {
    v1::Laser* l = out->add_lasers();
    to_proto(laser.mount, l->mutable_mount());
    l->set_angle_min(laser.angle_min_rad);
    l->set_angle_increment(laser.angle_increment_rad);
    l->set_range_min(laser.range_min_m);
    l->set_range_max(laser.range_max_m);
    // NaN and +-inf travel as they are: all mean no return (rules/scan_rules.h).
    l->mutable_ranges()->Add(laser.ranges_m.begin(), laser.ranges_m.end());
  }
}

void to_proto(const OdometryDelta& delta, v1::OdometryDelta* out) {
  out->set_dx(delta.dx_m);
  out->set_dy(delta.dy_m);
  out->set_dtheta(delta.dtheta_rad);
}

void to_proto(const SessionConfig& config, v1::SessionConfig* out) {
  out->set_preset(config.preset());
  out->set_optimizer(config.optimizer());
  if (config.seed()) out->set_seed(*config.seed());
  if (const std::optional<Pose2>& pose = config.initial_pose()) {
    out->mutable_initial_pose()->set_x(pose->x);
    out->mutable_initial_pose()->set_y(pose->y);
    out->mutable_initial_pose()->set_theta(pose->theta);
  }
  for (const SessionConfig::Override& o : config.overrides()) {
    v1::ConfigOverride* wire = out->add_overrides();
    wire->set_key(o.key);
    if (const double* d = std::get_if<double>(&o.value)) {
      wire->set_number(*d);
    } else if (const int64_t* i = std::get_if<int64_t>(&o.value)) {
      wire->set_integer(*i);
    } else if (const bool* b = std::get_if<bool>(&o.value)) {
      wire->set_flag(*b);
    } else {
      wire->set_choice(std::get<std::string>(o.value));
    }
  }
}

PoseEstimate from_proto(const v1::PoseEstimate& estimate) {
  PoseEstimate out;
  out.sequence = estimate.sequence();
  out.timestamp_s = estimate.timestamp();
  out.status = from_proto(estimate.status());
  out.has_pose = estimate.has_pose();
  out.pose = from_proto(estimate.pose());
  out.fitness_m = estimate.fitness();
  out.repeats = estimate.repeats();
  out.evaluations = estimate.evaluations();
  out.compute_ms = estimate.compute_ms();
  out.dropped = estimate.dropped();
  out.rejection = estimate.rejection();
  if (estimate.has_anchor()) {
    out.anchor = AnchorPose{estimate.anchor_timestamp(), from_proto(estimate.anchor_pose())};
  }
  out.covariance = from_proto(estimate.covariance());
  out.hypotheses.reserve(static_cast<size_t>(estimate.hypotheses_size()));
  for (const v1::Hypothesis& wire : estimate.hypotheses()) {
    out.hypotheses.push_back({from_proto(wire.pose()),
                              from_proto(wire.covariance()).value_or(PoseCovariance{}),
                              wire.evidence(), wire.share()});
  }
  return out;
}

Status from_grpc(const grpc::Status& status) {
  if (status.ok()) return Status::Ok();
  return make_status(static_cast<StatusCode>(status.error_code()), status.error_message());
}

Status validate(const Scan& scan) {
  if (scan_rules::Refusal r = scan_rules::check_timestamp(scan.timestamp_s)) {
    return invalid(std::move(*r));
  }
  if (scan_rules::Refusal r = scan_rules::check_scan(scan)) return invalid(std::move(*r));
  return Status::Ok();
}

Status validate(const OdometryDelta& delta) {
  if (scan_rules::Refusal r =
          scan_rules::check_odometry(delta.dx_m, delta.dy_m, delta.dtheta_rad)) {
    return invalid(std::move(*r));
  }
  return Status::Ok();
}

}  // namespace psoloc::client
