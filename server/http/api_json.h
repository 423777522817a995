#pragma once

// The documents of the HTTP API (/api/v1/...) and of the estimate stream, as JSON.
// Units are the core's: metres, radians, milliseconds; poses in the map frame.
// docs/operator.md describes every field.

#include <optional>
#include <string>
#include <vector>

#include "core/map/map.h"
#include "psoloc/v1/map_service.pb.h"
#include "server/http/json_writer.h"
#include "server/http/live_session.h"

namespace psoloc {

// One open session as the API lists it.
struct SessionSummary {
  std::string id;
  std::string map_name;
  bool streaming = false;  // a Localize stream is attached
  double idle_s = 0.0;
  LiveStats stats;
  std::optional<LiveEstimate> latest;
};

// {"maps": [{name, kind, walls, width, height, resolution, sessions}]}
std::string maps_document(const std::vector<v1::MapInfo>& maps,
                          const std::vector<SessionSummary>& sessions);
// {"name", "kind": "walls", "bounds", "polygons": [[x0, y0, x1, y1, ...]], "segments":
// [[ax, ay, bx, by]]} or {"name", "kind": "grid", "bounds", "width", "height",
// "resolution", "origin": pose, "png": base64 of the grid as a gray PNG, top row first}.
std::string map_document(const std::string& name, const Map& map);
// {"sessions": [summary]}
std::string sessions_document(const std::vector<SessionSummary>& sessions);
// One summary plus "trail": [x0, y0, x1, y1, ...] (verified poses, oldest first).
std::string session_document(const SessionSummary& session, const std::vector<Pose2>& trail);

// One message of /api/v1/sessions/{id}/stream: {"type": "estimate", "session", "index",
// "sequence", "timestamp", "status", "pose", "covariance" (row-major 9 or null),
// "hypotheses": [{pose, covariance, evidence, share}], "scan": [x0, y0, ...] (the
// returns' endpoints in the map frame, at most kMaxStreamedEndpoints), "fitness",
// "repeats", "compute_ms", "latency_ms", "dropped", "skipped" (estimates this viewer
// did not get since its previous message), "stats"}.
std::string estimate_message(const std::string& session_id, const LiveEstimate& estimate,
                             uint64_t skipped, const LiveStats& stats);
// {"type": "closed", "session"}: the session ended; the stream closes after it.
std::string closed_message(const std::string& session_id);

inline constexpr size_t kMaxStreamedEndpoints = 4096;

// The returns' endpoints of `scan` taken at robot pose `pose`, in the map frame,
// thinned evenly to at most `max_points`.
std::vector<Eigen::Vector2d> scan_endpoints(const Scan& scan, const Pose2& pose, size_t max_points);

// {"error": message}
std::string error_document(const std::string& message);

}  // namespace psoloc
