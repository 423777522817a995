#pragma once

// ServerMetrics: psoloc's metric set on a MetricsRegistry, named once here. Counters
// and histograms are updated where things happen (the session taps, the gRPC
// interceptor, the HTTP connections); the state gauges (sessions, maps) are read
// from the server at each scrape (update_state_gauges).

#include <array>
#include <string>

#include "core/localize/localizer.h"
#include "server/http/metrics_registry.h"

namespace psoloc {

class MapStore;
class SessionManager;

class ServerMetrics {
  MetricsRegistry registry_;  // first: the references below point into it

 public:
  // `version` and `commit` become psoloc_build_info's labels.
  ServerMetrics(const std::string& version, const std::string& commit);
  ServerMetrics(const ServerMetrics&) = delete;
  ServerMetrics& operator=(const ServerMetrics&) = delete;

  MetricsRegistry& registry() { return registry_; }

  Counter& scans_received;
  Counter& scans_answered;
  Counter& scans_dropped;
  Histogram& compute_seconds;  // LocalizationResult::compute_ms
  Histogram& latency_seconds;  // a scan's receipt to its estimate: queueing + compute
  Gauge& viewers;              // WebSocket viewers connected
  Counter& viewer_messages;    // estimate messages sent to viewers
  Counter& viewer_skipped;     // estimates a viewer did not get (throttle or slow viewer)

  void count_estimate(LocalizationStatus status) { estimates_[static_cast<size_t>(status)]->inc(); }
  // One finished RPC: full method name ("/psoloc.v1.SessionService/Localize") and code.
  void count_rpc(const std::string& method, const std::string& code);
  void count_http_request(int status);

  // Sessions by state and stored maps, read now.
  void update_state_gauges(const SessionManager& sessions, const MapStore& maps);

 private:
  std::array<Counter*, kLocalizationStatusCount> estimates_{};
};

}  // namespace psoloc
