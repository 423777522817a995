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
  out->set_yaml(config.yaml());
  out->set_yaml_name(config.yaml_name());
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

SessionConfig from_proto(const v1::SessionConfig& p) {
  SessionConfig config(p.preset());
  if (!p.yaml().empty()) config.yaml(p.yaml(), p.yaml_name());
  if (!p.optimizer().empty()) config.optimizer(p.optimizer());
  if (p.has_seed()) config.seed(p.seed());
  if (p.has_initial_pose()) config.initial_pose(from_proto(p.initial_pose()));
  for (const v1::ConfigOverride& o : p.overrides()) {
    switch (o.value_case()) {
      case v1::ConfigOverride::kNumber:
        config.number(o.key(), o.number());
        break;
      case v1::ConfigOverride::kInteger:
        config.integer(o.key(), o.integer());
        break;
      case v1::ConfigOverride::kFlag:
        config.flag(o.key(), o.flag());
        break;
      case v1::ConfigOverride::kChoice:
        config.choice(o.key(), o.choice());
        break;
      default:
        break;  // no value: the server refuses such an override, so it never stores one
    }
  }
  return config;
}

SessionInfo from_proto(const v1::SessionInfo& p) {
  SessionInfo info;
  info.id = p.id();
  info.map_name = p.map_name();
  info.config = from_proto(p.config());
  switch (p.state()) {
    case v1::SESSION_OPEN:
      info.state = ServerSessionState::kOpen;
      break;
    case v1::SESSION_STREAMING:
      info.state = ServerSessionState::kStreaming;
      break;
    default:
      info.state = ServerSessionState::kUnspecified;
  }
  const v1::SessionCounters& c = p.counters();
  info.counters.scans = c.scans();
  info.counters.answered = c.answered();
  info.counters.dropped = c.dropped();
  info.counters.rejected = c.rejected();
  info.counters.repeats = c.repeats();
  info.counters.unverified = c.unverified();
  info.counters.localized = c.localized();
  info.counters.compute_ms = c.compute_ms();
  info.idle_seconds = p.idle_seconds();
  info.last_status = from_proto(p.last_status());
  if (p.has_last_pose()) info.last_pose = from_proto(p.last_pose());
  return info;
}

LocalizeOnceResult from_proto(const v1::LocalizeOnceResponse& p) {
  LocalizeOnceResult r;
  r.status = from_proto(p.status());
  r.first_pose = from_proto(p.first_pose());
  r.second_pose = from_proto(p.second_pose());
  r.fitness_m = p.fitness();
  r.repeats = p.repeats();
  r.evaluations = p.evaluations();
  r.compute_ms = p.compute_ms();
  return r;
}

namespace {

void grid_to_proto(const OccupancyGrid& grid, v1::OccupancyGrid* g) {
  g->set_width(grid.width);
  g->set_height(grid.height);
  g->set_resolution(grid.resolution_m);
  to_proto(grid.origin, g->mutable_origin());
  g->set_cells(std::string(grid.cells.begin(), grid.cells.end()));
  g->set_occupied_threshold(grid.occupied_threshold_pct);
  g->set_free_threshold(grid.free_threshold_pct);
}

OccupancyGrid grid_from_proto(const v1::OccupancyGrid& g) {
  OccupancyGrid grid;
  grid.width = g.width();
  grid.height = g.height();
  grid.resolution_m = g.resolution();
  grid.origin = from_proto(g.origin());
  grid.cells.reserve(g.cells().size());
  for (const char c : g.cells()) grid.cells.push_back(static_cast<int8_t>(c));
  grid.occupied_threshold_pct = g.occupied_threshold();
  grid.free_threshold_pct = g.free_threshold();
  return grid;
}

}  // namespace

void to_proto(const Map& map, v1::Map* out) {
  out->Clear();
  out->set_name(map.name);
  const auto point = [](const Point2& p, v1::Point2* o) {
    o->set_x(p.x);
    o->set_y(p.y);
  };
  if (const WallMap* walls = std::get_if<WallMap>(&map.content)) {
    v1::WallMap* w = out->mutable_walls();
    for (const std::vector<Point2>& polygon : walls->polygons) {
      v1::Polygon* poly = w->add_polygons();
      for (const Point2& corner : polygon) point(corner, poly->add_corners());
    }
    for (const WallSegment& segment : walls->segments) {
      v1::WallSegment* seg = w->add_segments();
      point(segment.a, seg->mutable_a());
      point(segment.b, seg->mutable_b());
    }
    if (walls->free_space) grid_to_proto(*walls->free_space, w->mutable_free_space());
    return;
  }
  grid_to_proto(std::get<OccupancyGrid>(map.content), out->mutable_grid());
}

Map from_proto(const v1::Map& p) {
  Map map;
  map.name = p.name();
  const auto point = [](const v1::Point2& o) { return Point2{o.x(), o.y()}; };
  if (p.has_grid()) {
    map.content = grid_from_proto(p.grid());
    return map;
  }
  WallMap walls;
  for (const v1::Polygon& poly : p.walls().polygons()) {
    std::vector<Point2>& corners = walls.polygons.emplace_back();
    for (const v1::Point2& corner : poly.corners()) corners.push_back(point(corner));
  }
  for (const v1::WallSegment& seg : p.walls().segments()) {
    walls.segments.push_back({point(seg.a()), point(seg.b())});
  }
  if (p.walls().has_free_space()) walls.free_space = grid_from_proto(p.walls().free_space());
  map.content = std::move(walls);
  return map;
}

MapInfo from_proto(const v1::MapInfo& p) {
  return {p.name(), p.kind(), p.size_bytes(), p.walls(), p.width(), p.height(), p.resolution()};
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
