#include "server/http/api_json.h"

#include <algorithm>

#include "core/io/image.h"
#include "core/io/png_image.h"
#include "server/http/base64.h"

namespace psoloc {

namespace {

void write_pose(JsonWriter& w, const Pose2& pose) {
  w.begin_object().field("x", pose.x).field("y", pose.y).field("theta", pose.theta).end_object();
}

void write_covariance(JsonWriter& w, const PoseCovariance& c) {
  w.begin_array();
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 3; ++col) w.value(c(row, col), 9);
  }
  w.end_array();
}

void write_bounds(JsonWriter& w, const Eigen::Vector2d& min, const Eigen::Vector2d& max) {
  w.key("bounds").begin_object();
  w.key("min").begin_array().value(min.x()).value(min.y()).end_array();
  w.key("max").begin_array().value(max.x()).value(max.y()).end_array();
  w.end_object();
}

void write_stats(JsonWriter& w, const LiveStats& s) {
  w.begin_object()
      .field("scans_received", s.scans_received)
      .field("estimates", s.estimates)
      .field("answered", s.answered)
      .field("dropped", s.dropped)
      .field("localized", s.localized)
      .field("repeats", s.repeats)
      .field("scans_per_s", s.scans_per_s)
      .field("localized_fraction", s.localized_fraction)
      .field("latency_p50_ms", s.latency_p50_ms)
      .field("latency_p99_ms", s.latency_p99_ms)
      .field("compute_p50_ms", s.compute_p50_ms)
      .end_object();
}

void write_summary_fields(JsonWriter& w, const SessionSummary& s) {
  w.field("id", s.id)
      .field("map", s.map_name)
      .field("state", s.streaming ? "streaming" : "open")
      .field("idle_s", s.idle_s);
  w.key("stats");
  write_stats(w, s.stats);
  w.key("last");
  if (!s.latest.has_value()) {
    w.null();
    return;
  }
  const Estimate& e = s.latest->observed->estimate;
  w.begin_object()
      .field("index", s.latest->index)
      .field("sequence", e.sequence)
      .field("timestamp", e.timestamp_s)
      .field("status", to_string(e.result.status));
  w.key("pose");
  if (e.result.has_pose) {
    write_pose(w, e.result.pose);
  } else {
    w.null();
  }
  w.field("fitness", e.result.fitness).end_object();
}

// The grid as map_saver paints it (free white, occupied black, unknown gray), with
// occupancies in between shaded; row 0 of the image is the top of the map.
Image8 grid_image(const OccupancyGrid& grid) {
  Image8 image;
  image.width = grid.width;
  image.height = grid.height;
  image.channels = 1;
  image.pixels.resize(static_cast<size_t>(grid.width) * static_cast<size_t>(grid.height));
  for (int row = 0; row < grid.height; ++row) {
    for (int col = 0; col < grid.width; ++col) {
      const int8_t v = grid.at(col, row);
      uint8_t gray = 205;
      if (v >= 0) {
        gray = grid.is_occupied(col, row) ? 0
               : grid.is_free(col, row)   ? 254
                                          : static_cast<uint8_t>(254 - v * 2);
      }
      image.pixels[static_cast<size_t>(grid.height - 1 - row) * static_cast<size_t>(grid.width) +
                   static_cast<size_t>(col)] = gray;
    }
  }
  return image;
}

}  // namespace

std::string maps_document(const std::vector<v1::MapInfo>& maps,
                          const std::vector<SessionSummary>& sessions) {
  JsonWriter w;
  w.begin_object().key("maps").begin_array();
  for (const v1::MapInfo& info : maps) {
    const auto users =
        std::count_if(sessions.begin(), sessions.end(),
                      [&](const SessionSummary& s) { return s.map_name == info.name(); });
    w.begin_object()
        .field("name", info.name())
        .field("kind", info.kind())
        .field("walls", info.walls())
        .field("width", info.width())
        .field("height", info.height())
        .field("resolution", info.resolution())
        .field("sessions", static_cast<int64_t>(users))
        .end_object();
  }
  w.end_array().end_object();
  return w.take();
}

std::string map_document(const std::string& name, const Map& map) {
  JsonWriter w;
  w.begin_object().field("name", name);
  if (const auto* walls = std::get_if<WallMap>(&map)) {
    const auto [min, max] = walls->bounds();
    w.field("kind", "walls");
    write_bounds(w, min, max);
    w.key("polygons").begin_array();
    for (const Polygon& polygon : walls->polygons) {
      w.begin_array();
      for (const Eigen::Vector2d& corner : polygon) w.value(corner.x()).value(corner.y());
      w.end_array();
    }
    w.end_array().key("segments").begin_array();
    for (const Segment& s : walls->segments) {
      w.begin_array().value(s.a.x()).value(s.a.y()).value(s.b.x()).value(s.b.y()).end_array();
    }
    w.end_array();
  } else {
    const auto& grid = std::get<OccupancyGrid>(map);
    const auto [min, max] = grid.bounds();
    w.field("kind", "grid");
    write_bounds(w, min, max);
    w.field("width", grid.width)
        .field("height", grid.height)
        .field("resolution", grid.resolution_m);
    w.key("origin");
    write_pose(w, grid.origin);
    Result<std::string> png = encode_png(grid_image(grid));
    w.key("png");
    if (png.ok()) {
      w.value(base64_encode(*png));
    } else {
      w.null();
      w.field("png_error", png.error());
    }
  }
  w.end_object();
  return w.take();
}

std::string sessions_document(const std::vector<SessionSummary>& sessions) {
  JsonWriter w;
  w.begin_object().key("sessions").begin_array();
  for (const SessionSummary& s : sessions) {
    w.begin_object();
    write_summary_fields(w, s);
    w.end_object();
  }
  w.end_array().end_object();
  return w.take();
}

std::string session_document(const SessionSummary& session, const std::vector<Pose2>& trail) {
  JsonWriter w;
  w.begin_object();
  write_summary_fields(w, session);
  w.key("trail").begin_array();
  for (const Pose2& p : trail) w.value(p.x, 3).value(p.y, 3);
  w.end_array().end_object();
  return w.take();
}

std::vector<Eigen::Vector2d> scan_endpoints(const Scan& scan, const Pose2& pose,
                                            size_t max_points) {
  std::vector<Eigen::Vector2d> points;
  for (const Laser& laser : scan.lasers) {
    const Pose2 laser_pose = pose * laser.mount;
    for (size_t i = 0; i < laser.ranges_m.size(); ++i) {
      if (!laser.is_return(i)) continue;
      const double angle = laser.beam_angle(i);
      const double r = laser.ranges_m[i];
      points.push_back(laser_pose * Eigen::Vector2d(r * std::cos(angle), r * std::sin(angle)));
    }
  }
  if (max_points == 0 || points.size() <= max_points) return points;
  std::vector<Eigen::Vector2d> thinned;
  thinned.reserve(max_points);
  for (size_t k = 0; k < max_points; ++k) thinned.push_back(points[k * points.size() / max_points]);
  return thinned;
}

std::string estimate_message(const std::string& session_id, const LiveEstimate& estimate,
                             uint64_t skipped, const LiveStats& stats) {
  const ObservedEstimate& observed = *estimate.observed;
  const Estimate& e = observed.estimate;
  const LocalizationResult& r = e.result;
  JsonWriter w;
  w.begin_object()
      .field("type", "estimate")
      .field("session", session_id)
      .field("index", estimate.index)
      .field("sequence", e.sequence)
      .field("timestamp", e.timestamp_s)
      .field("status", to_string(r.status));
  w.key("pose");
  if (r.has_pose) {
    write_pose(w, r.pose);
  } else {
    w.null();
  }
  w.key("covariance");
  if (r.covariance.has_value()) {
    write_covariance(w, *r.covariance);
  } else {
    w.null();
  }
  w.key("hypotheses").begin_array();
  for (const PoseHypothesis& h : r.hypotheses) {
    w.begin_object().key("pose");
    write_pose(w, h.pose);
    w.key("covariance");
    write_covariance(w, h.covariance);
    w.field("evidence", h.evidence).field("share", h.share).end_object();
  }
  w.end_array();
  w.key("scan").begin_array();
  if (r.has_pose) {
    for (const Eigen::Vector2d& p : scan_endpoints(observed.scan, r.pose, kMaxStreamedEndpoints)) {
      w.value(p.x(), 3).value(p.y(), 3);  // millimetres keep the message small
    }
  }
  w.end_array();
  w.field("fitness", r.fitness)
      .field("repeats", r.repeats)
      .field("compute_ms", r.compute_ms)
      .field("latency_ms", observed.latency_ms)
      .field("dropped", e.dropped)
      .field("skipped", skipped);
  w.key("stats");
  write_stats(w, stats);
  w.end_object();
  return w.take();
}

std::string closed_message(const std::string& session_id) {
  JsonWriter w;
  w.begin_object().field("type", "closed").field("session", session_id).end_object();
  return w.take();
}

std::string error_document(const std::string& message) {
  JsonWriter w;
  w.begin_object().field("error", message).end_object();
  return w.take();
}

}  // namespace psoloc
