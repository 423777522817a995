#include "server/http/server_metrics.h"

#include "server/session/session_manager.h"
#include "server/storage/map_store.h"

namespace psoloc {

namespace {

// Seconds: 0.5 ms (a tracking scan) to 10 s (a hard global search on a large map).
const std::vector<double> kTimeBuckets = {0.0005, 0.001, 0.0025, 0.005, 0.01, 0.025, 0.05,
                                          0.1,    0.25,  0.5,    1.0,   2.5,  5.0,   10.0};

}  // namespace

ServerMetrics::ServerMetrics(const std::string& version, const std::string& commit)
    : scans_received(
          registry_.counter("psoloc_scans_received_total", "Scans received on Localize streams")),
      scans_answered(
          registry_.counter("psoloc_scans_answered_total", "Estimates the Localize streams took")),
      scans_dropped(registry_.counter(
          "psoloc_scans_dropped_total",
          "Scans coalesced away by backpressure, or whose estimate no stream received")),
      compute_seconds(registry_.histogram("psoloc_compute_seconds",
                                          "Localization compute time per scan", kTimeBuckets)),
      latency_seconds(registry_.histogram(
          "psoloc_latency_seconds",
          "From a scan's receipt to its estimate (queueing plus compute), per scan", kTimeBuckets)),
      viewers(registry_.gauge("psoloc_http_viewers", "WebSocket viewers connected")),
      viewer_messages(registry_.counter("psoloc_http_viewer_messages_total",
                                        "Estimate messages sent to WebSocket viewers")),
      viewer_skipped(
          registry_.counter("psoloc_http_viewer_skipped_total",
                            "Estimates a viewer did not get (20 Hz throttle or a slow viewer)")) {
  registry_
      .gauge("psoloc_build_info", "The server's version and git commit",
             {{"version", version}, {"commit", commit}})
      .set(1.0);
  for (int i = 0; i < kLocalizationStatusCount; ++i) {
    const auto status = static_cast<LocalizationStatus>(i);
    estimates_[static_cast<size_t>(i)] = &registry_.counter(
        "psoloc_estimates_total", "Estimates computed, by status", {{"status", to_string(status)}});
  }
  // Registered now so a scrape shows them (at 0) before the first session.
  registry_.gauge("psoloc_sessions", "Open sessions by state", {{"state", "open"}});
  registry_.gauge("psoloc_sessions", "Open sessions by state", {{"state", "streaming"}});
  registry_.gauge("psoloc_maps", "Maps stored");
}

void ServerMetrics::count_rpc(const std::string& method, const std::string& code) {
  registry_
      .counter("psoloc_rpcs_total", "gRPC calls finished, by method and status code",
               {{"method", method}, {"code", code}})
      .inc();
}

void ServerMetrics::count_http_request(int status) {
  registry_
      .counter("psoloc_http_requests_total", "HTTP requests answered, by status code",
               {{"code", std::to_string(status)}})
      .inc();
}

void ServerMetrics::update_state_gauges(const SessionManager& sessions, const MapStore& maps) {
  double open = 0.0;
  double streaming = 0.0;
  for (const auto& session : sessions.list()) {
    if (session->attached()) {
      streaming += 1.0;
    } else {
      open += 1.0;
    }
  }
  registry_.gauge("psoloc_sessions", "", {{"state", "open"}}).set(open);
  registry_.gauge("psoloc_sessions", "", {{"state", "streaming"}}).set(streaming);
  registry_.gauge("psoloc_maps", "").set(static_cast<double>(maps.size()));
}

}  // namespace psoloc
