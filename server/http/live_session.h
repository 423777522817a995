#pragma once

// LiveSession: what the operator's view knows about one session, fed by the session
// itself through its SessionTap: the latest estimate (with its scan), rolling
// statistics for the status panel, and the trail of verified poses. Viewers
// (WebSocket streams) subscribe and are told when a new estimate is there; they pull
// it at their own pace, so the session never waits for them.
//
// Thread-safety: the tap calls come from the localization path, the rest from the
// HTTP thread; one short mutex guards the state, and no call blocks on a viewer.

#include <chrono>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry/pose2.h"
#include "server/session/session_tap.h"

namespace psoloc {

class ServerMetrics;

// Told (from any thread) that a LiveSession has something new. Must return at once.
class EstimateSubscriber {
 public:
  virtual ~EstimateSubscriber() = default;
  virtual void estimate_available() = 0;  // a new estimate, or the session closed
};

// One estimate with its place in the session's sequence of estimates.
struct LiveEstimate {
  uint64_t index = 0;  // 1 for the session's first estimate, then +1 per estimate
  std::shared_ptr<const ObservedEstimate> observed;
};

// The status panel's numbers.
struct LiveStats {
  uint64_t scans_received = 0;
  uint64_t estimates = 0;
  uint64_t answered = 0;
  uint64_t dropped = 0;
  uint64_t localized = 0;
  uint64_t repeats = 0;             // ALM reruns in total
  double scans_per_s = 0.0;         // received, over the last kRateWindow
  double localized_fraction = 0.0;  // localized / estimates, 0 without estimates
  // Over the last kLatencyWindow estimates; 0 without estimates.
  double latency_p50_ms = 0.0;
  double latency_p99_ms = 0.0;
  double compute_p50_ms = 0.0;
};

class LiveSession final : public SessionTap {
 public:
  static constexpr std::chrono::seconds kRateWindow{5};
  static constexpr size_t kLatencyWindow = 256;
  // The trail keeps at most this many poses, thinning old ones by half when full.
  static constexpr size_t kTrailCapacity = 4096;

  LiveSession(std::string id, std::string map_name, ServerMetrics* metrics);

  const std::string& id() const { return id_; }
  const std::string& map_name() const { return map_name_; }

  // SessionTap (the localization path).
  void scan_received() override;
  void scan_rejected() override;
  void scan_dropped() override;
  void estimate_answered() override;
  void estimate_ready(std::shared_ptr<const ObservedEstimate> estimate) override;
  void closed() override;

  // The HTTP side.
  bool is_closed() const;
  std::optional<LiveEstimate> latest() const;
  LiveStats stats() const;
  std::vector<Pose2> trail() const;
  void subscribe(const std::shared_ptr<EstimateSubscriber>& subscriber);
  void unsubscribe(const EstimateSubscriber* subscriber);
  size_t subscribers() const;

 private:
  using Clock = std::chrono::steady_clock;
  void notify_locked(std::vector<std::shared_ptr<EstimateSubscriber>>* out);

  const std::string id_;
  const std::string map_name_;
  ServerMetrics* const metrics_;  // may be null (tests)
  const Clock::time_point opened_ = Clock::now();

  mutable std::mutex mutex_;
  bool closed_ = false;
  LiveStats counts_;                        // the counters; derived fields computed in stats()
  std::deque<Clock::time_point> receipts_;  // within kRateWindow
  std::vector<double> latencies_ms_;        // ring of kLatencyWindow
  std::vector<double> compute_ms_;          // ring of kLatencyWindow
  size_t ring_next_ = 0;
  std::optional<LiveEstimate> latest_;
  std::vector<Pose2> trail_;
  std::vector<std::weak_ptr<EstimateSubscriber>> subscribers_;
};

}  // namespace psoloc
