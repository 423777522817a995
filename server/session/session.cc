#include "server/session/session.h"

#include <boost/asio/post.hpp>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

namespace psoloc {

Session::Session(std::string id, std::string map_name, const LocalizerConfig& config,
                 std::unique_ptr<Localizer> localizer, const boost::asio::any_io_executor& pool,
                 std::shared_ptr<SessionTap> tap, std::string preset)
    : id_(std::move(id)),
      map_name_(std::move(map_name)),
      config_(config),
      localizer_(std::move(localizer)),
      strand_(boost::asio::make_strand(pool)),
      tap_(std::move(tap)),
      preset_(std::move(preset)),
      last_activity_(Clock::now()) {}

grpc::Status Session::attach(std::shared_ptr<EstimateSink> sink) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (closed_) return {grpc::StatusCode::NOT_FOUND, "session " + id_ + " is closed"};
  if (sink_ != nullptr) {
    return {grpc::StatusCode::FAILED_PRECONDITION,
            "session " + id_ + " already has a Localize stream attached; end it first"};
  }
  sink_ = std::move(sink);
  last_activity_ = Clock::now();
  spdlog::info("session={} event=attach", id_);
  return grpc::Status::OK;
}

void Session::detach(const EstimateSink* sink) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (sink_.get() != sink || sink == nullptr) return;
  sink_.reset();
  last_activity_ = Clock::now();
  spdlog::info("session={} event=detach scans={} answered={} dropped={}", id_, counters_.scans,
               counters_.answered, counters_.dropped);
}

void Session::submit(ScanRequest request) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++counters_.scans;
  last_activity_ = Clock::now();
  request.received_at = last_activity_;
  if (!first_scan_at_) first_scan_at_ = last_activity_;
  last_scan_at_ = last_activity_;
  if (tap_ != nullptr) tap_->scan_received();
  if (closed_) return;
  if (!busy_) {
    busy_ = true;
    current_ = std::move(request);
    current_dropped_ = 0;
    boost::asio::post(strand_, [self = shared_from_this()] { self->run_current(); });
  } else if (pending_.has_value()) {
    // Coalesce: the newer scan replaces the pending one; compose the odometry so the
    // delta still runs from the last computed scan to this one.
    spdlog::debug("session={} event=coalesce seq={} replaced_by={}", id_, pending_->sequence,
                  request.sequence);
    request.odometry_delta = pending_->odometry_delta * request.odometry_delta;
    pending_ = std::move(request);
    ++pending_dropped_;
    ++counters_.dropped;
    if (tap_ != nullptr) tap_->scan_dropped();
  } else {
    pending_ = std::move(request);
    pending_dropped_ = 0;
  }
}

void Session::run_current() {
  ScanRequest request;
  uint32_t dropped = 0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (closed_ || !current_.has_value() || localizer_ == nullptr) {
      busy_ = false;
      return;
    }
    request = std::move(*current_);
    current_.reset();
    dropped = current_dropped_ + carried_dropped_;
    carried_dropped_ = 0;
  }
  if (!request.rejection.empty()) {
    answer_rejected(std::move(request), dropped);
    return;
  }
  // Rejected scans' motion first: the delta runs from the last localized scan.
  request.odometry_delta = unapplied_delta_ * request.odometry_delta;
  unapplied_delta_ = Pose2();
  const auto start = Clock::now();
  LocalizationResult result = localizer_->process(request.scan, request.odometry_delta);
  const auto end = Clock::now();
  const double elapsed_ms = std::chrono::duration<double, std::milli>(end - start).count();
  if (result.compute_ms <= 0.0) result.compute_ms = elapsed_ms;

  Estimate estimate{request.sequence, request.timestamp_s, std::move(result), dropped};
  std::shared_ptr<EstimateSink> sink;
  bool publish = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const LocalizationResult& r = estimate.result;
    counters_.repeats += static_cast<uint64_t>(std::max(r.repeats, 0));
    counters_.compute_ms += r.compute_ms;
    if (r.status == LocalizationStatus::kLocalized) ++counters_.localized;
    if (r.status == LocalizationStatus::kUnverified) ++counters_.unverified;
    last_status_ = r.status;
    ++estimates_;
    latency_.add(std::chrono::duration<double, std::milli>(end - request.received_at).count());
    if (r.has_pose) last_pose_ = r.pose;
    sink = sink_;
    inflight_dropped_ = dropped;
    // An estimate computed after the close reached nobody: the live view leaves it out too.
    publish = !closed_;
  }
  spdlog::debug(
      "session={} event=estimate seq={} status={} dropped={} fitness={:.4f} repeats={} "
      "compute_ms={:.1f}",
      id_, estimate.sequence, to_string(estimate.result.status), dropped, estimate.result.fitness,
      estimate.result.repeats, estimate.result.compute_ms);
  const bool sent = sink != nullptr && sink->deliver(estimate);  // then delivered() continues
  if (tap_ != nullptr && publish) {
    // After deliver(): neither the estimate nor the scan is needed here any more.
    auto observed = std::make_shared<ObservedEstimate>();
    observed->estimate = std::move(estimate);
    observed->scan = std::move(request.scan);
    observed->latency_ms =
        std::chrono::duration<double, std::milli>(end - request.received_at).count();
    tap_->estimate_ready(std::move(observed));
  }
  if (!sent) delivered(false);
}

void Session::answer_rejected(ScanRequest request, uint32_t dropped) {
  unapplied_delta_ = unapplied_delta_ * request.odometry_delta;
  Estimate estimate{request.sequence, request.timestamp_s, {}, dropped};
  estimate.result.status = LocalizationStatus::kRejected;
  estimate.result.rejection = std::move(request.rejection);
  std::shared_ptr<EstimateSink> sink;
  uint64_t suppressed = 0;
  bool log = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++counters_.rejected;
    sink = sink_;
    inflight_dropped_ = dropped;
    // A robot with a broken driver sends every scan bad: one line per interval, with
    // the count of the others, keeps the log readable.
    const Clock::time_point now = Clock::now();
    if (now - last_rejection_log_ >= kRejectionLogInterval) {
      log = true;
      suppressed = unlogged_rejections_;
      unlogged_rejections_ = 0;
      last_rejection_log_ = now;
    } else {
      ++unlogged_rejections_;
    }
  }
  if (log) {
    spdlog::warn("session={} event=scan_rejected seq={} reason=\"{}\" rejected_since_last_line={}",
                 id_, estimate.sequence, estimate.result.rejection, suppressed);
  }
  if (tap_ != nullptr) tap_->scan_rejected();
  const bool sent = sink != nullptr && sink->deliver(estimate);
  if (!sent) delivered(false);
}

void Session::delivered(bool ok) {
  std::vector<std::function<void()>> callbacks;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (ok) {
      ++counters_.answered;
      if (tap_ != nullptr) tap_->estimate_answered();
    } else {
      // Nobody received this estimate: count it (and what it covered) in the next one.
      carried_dropped_ += 1 + inflight_dropped_;
      ++counters_.dropped;
      if (tap_ != nullptr) tap_->scan_dropped();
    }
    inflight_dropped_ = 0;
    advance_locked(&callbacks);
  }
  for (auto& callback : callbacks) callback();
}

void Session::advance_locked(std::vector<std::function<void()>>* idle_callbacks) {
  last_activity_ = Clock::now();
  if (!closed_ && pending_.has_value()) {
    current_ = std::move(pending_);
    current_dropped_ = pending_dropped_;
    pending_.reset();
    pending_dropped_ = 0;
    boost::asio::post(strand_, [self = shared_from_this()] { self->run_current(); });
    return;
  }
  busy_ = false;
  pending_.reset();
  idle_callbacks->swap(idle_callbacks_);
}

void Session::when_idle(std::function<void()> callback) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (busy_ && !closed_) {
      idle_callbacks_.push_back(std::move(callback));
      return;
    }
  }
  callback();
}

void Session::change_localizer(std::function<Status(Localizer&)> change,
                               std::function<void(const grpc::Status&)> done) {
  boost::asio::post(strand_, [self = shared_from_this(), change = std::move(change),
                              done = std::move(done)] {
    if (self->closed() || self->localizer_ == nullptr) {
      done({grpc::StatusCode::NOT_FOUND, "session " + self->id_ + " is closed"});
      return;
    }
    const Status s = change(*self->localizer_);
    done(s.ok() ? grpc::Status::OK : grpc::Status(grpc::StatusCode::INVALID_ARGUMENT, s.error()));
  });
}

void Session::close(const grpc::Status& reason) {
  std::shared_ptr<EstimateSink> sink;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (closed_) return;
    closed_ = true;
    pending_.reset();
    idle_callbacks_.clear();
    sink = std::move(sink_);
  }
  spdlog::info("session={} event=close reason=\"{}\" {}", id_, reason.error_message(), summary());
  if (sink != nullptr) sink->finish(reason);
  // On the strand, so a computation in progress finishes first: the live view gets the
  // estimate the client may already hold before it hears of the close, and the localizer
  // is released only when nothing uses it.
  boost::asio::post(strand_, [self = shared_from_this()] {
    if (self->tap_ != nullptr) self->tap_->closed();
    self->localizer_.reset();
  });
}

std::string Session::summary() const {
  std::lock_guard<std::mutex> lock(mutex_);
  const double duration_s =
      first_scan_at_ ? std::chrono::duration<double>(last_scan_at_ - *first_scan_at_).count() : 0.0;
  // n scans span n - 1 intervals.
  const double rate_hz = counters_.scans > 1 && duration_s > 0.0
                             ? static_cast<double>(counters_.scans - 1) / duration_s
                             : 0.0;
  const double localized_pct = estimates_ > 0 ? 100.0 * static_cast<double>(counters_.localized) /
                                                    static_cast<double>(estimates_)
                                              : 0.0;
  return fmt::format(
      "map={} preset={} scans={} duration_s={:.1f} rate_hz={:.2f} localized_pct={:.1f} "
      "latency_p50_ms={:.2f} latency_p99_ms={:.2f} dropped={}",
      map_name_, preset_, counters_.scans, duration_s, rate_hz, localized_pct,
      latency_.quantile_ms(0.50), latency_.quantile_ms(0.99), counters_.dropped);
}

bool Session::closed() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return closed_;
}

bool Session::attached() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return sink_ != nullptr;
}

double Session::idle_seconds(Clock::time_point now) const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (busy_) return 0.0;
  return std::chrono::duration<double>(now - last_activity_).count();
}

SessionSnapshot Session::info() const {
  const double idle = idle_seconds();
  std::lock_guard<std::mutex> lock(mutex_);
  return {id_, map_name_, config_, sink_ != nullptr, counters_, idle, last_status_, last_pose_};
}

}  // namespace psoloc
