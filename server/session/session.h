#pragma once

// Session: one robot's localization session. It owns its core Localizer, a strand
// of the server's worker pool (so its scans are computed in order, never on a gRPC
// thread), its counters, and a single pending slot for backpressure.
//
// Backpressure (coalescing): a session computes one scan at a time, and sends its
// estimate before starting the next. A scan that arrives meanwhile waits in the
// pending slot; a newer one replaces it, composing the odometry (SE(2):
// pending_delta * new_delta) so no motion is lost, and the next estimate's
// `dropped` counts the scans coalesced away. An estimate that cannot be delivered
// (no stream attached) is counted in the next estimate's `dropped` too. So memory per
// session is bounded and every scan is either answered or counted.

#include <boost/asio/any_io_executor.hpp>
#include <boost/asio/strand.hpp>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <grpcpp/support/status.h>

#include "core/localize/localizer.h"
#include "core/localize/localizer_config.h"
#include "server/session/estimate_sink.h"
#include "server/session/latency_histogram.h"
#include "server/session/session_snapshot.h"
#include "server/session/session_tap.h"

namespace psoloc {

struct ScanRequest {
  uint64_t sequence = 0;
  double timestamp_s = 0.0;
  Scan scan;
  Pose2 odometry_delta;  // since the previous scan sent to this session, robot frame
  std::chrono::steady_clock::time_point received_at;  // set by Session::submit
  // Non-empty: the edge refused this scan (the reason names the field). It is answered
  // with kRejected in its turn, never localized, and its odometry (identity when that
  // was what was refused) is carried to the next scan that is.
  std::string rejection;
};

class Session : public std::enable_shared_from_this<Session> {
 public:
  using Clock = std::chrono::steady_clock;
  // At most one log line per session per interval for rejected scans.
  static constexpr std::chrono::seconds kRejectionLogInterval{10};

  // `tap` (may be null) watches the session for the operator's view and the metrics.
  Session(std::string id, std::string map_name, const LocalizerConfig& config,
          std::unique_ptr<Localizer> localizer, const boost::asio::any_io_executor& pool,
          std::shared_ptr<SessionTap> tap = nullptr, std::string preset = "default");

  const std::string& id() const { return id_; }
  const std::string& map_name() const { return map_name_; }

  // Attaches a stream: FAILED_PRECONDITION while another stream is attached (the
  // first one keeps the session; see docs in session_service), NOT_FOUND once closed.
  grpc::Status attach(std::shared_ptr<EstimateSink> sink);
  void detach(const EstimateSink* sink);

  // Queues a validated scan, or a refused one to answer with kRejected (any thread;
  // never blocks on compute).
  void submit(ScanRequest request);
  // The sink finished sending the last estimate (ok = false: the client is gone).
  void delivered(bool ok);
  // Runs `callback` once nothing is pending, computing or being sent (maybe now).
  void when_idle(std::function<void()> callback);

  // Runs `change` on the localizer on the session's strand, between two scans (a
  // pose hint, a relocalization: it applies from the next scan computed), then
  // `done` with its status (NOT_FOUND once closed). Never blocks the caller.
  void change_localizer(std::function<Status(Localizer&)> change,
                        std::function<void(const grpc::Status&)> done);

  // Ends the session: the stream is finished with `reason`, pending work dropped, and
  // the localizer released (after a computation in progress ends).
  void close(const grpc::Status& reason);

  bool closed() const;
  bool attached() const;
  // Seconds since the last activity, 0 while a scan is in flight.
  double idle_seconds(Clock::time_point now = Clock::now()) const;
  SessionSnapshot info() const;
  // One line for the operator's log, written at close: "map=lab preset=default
  // scans=1200 duration_s=120.0 rate_hz=10.0 localized_pct=98.5 latency_p50_ms=0.7
  // latency_p99_ms=2.1 dropped=0" (rate over the first to last scan received;
  // latency from a scan's receipt to its estimate).
  std::string summary() const;

 private:
  void run_current();                                           // on the strand
  void answer_rejected(ScanRequest request, uint32_t dropped);  // on the strand
  void advance_locked(std::vector<std::function<void()>>* idle_callbacks);

  const std::string id_;
  const std::string map_name_;
  const LocalizerConfig config_;
  std::unique_ptr<Localizer> localizer_;  // touched only on the strand
  // Motion of rejected scans not yet given to the localizer (strand only).
  Pose2 unapplied_delta_;
  boost::asio::strand<boost::asio::any_io_executor> strand_;
  const std::shared_ptr<SessionTap> tap_;
  const std::string preset_;  // as the client asked for it, for the summary

  mutable std::mutex mutex_;  // guards everything below
  bool closed_ = false;
  bool busy_ = false;  // a scan is computing or its estimate is being sent
  std::optional<ScanRequest> current_;
  uint32_t current_dropped_ = 0;
  std::optional<ScanRequest> pending_;
  uint32_t pending_dropped_ = 0;
  uint32_t carried_dropped_ = 0;   // estimates no stream received
  uint32_t inflight_dropped_ = 0;  // `dropped` of the estimate being sent
  std::shared_ptr<EstimateSink> sink_;
  std::vector<std::function<void()>> idle_callbacks_;
  Clock::time_point last_activity_;
  SessionCounters counters_;
  std::optional<LocalizationStatus> last_status_;
  std::optional<Pose2> last_pose_;
  std::optional<Clock::time_point> first_scan_at_;
  Clock::time_point last_scan_at_;
  uint64_t estimates_ = 0;  // computed, delivered or not (rejections are not)
  // Rejections logged at most once per kRejectionLogInterval; the rest are summed.
  Clock::time_point last_rejection_log_{};
  uint64_t unlogged_rejections_ = 0;
  LatencyHistogram latency_;
};

}  // namespace psoloc
