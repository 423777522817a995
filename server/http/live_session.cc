#include "server/http/live_session.h"

#include <algorithm>
#include <cmath>

#include "core/common/sample_stats.h"
#include "server/http/server_metrics.h"

namespace psoloc {

namespace {

// The trail grows by a pose once the robot moved this far from the last one.
constexpr double kTrailStepM = 0.02;
constexpr double kTrailStepRad = 2.0 * M_PI / 180.0;

// The live view shows 0 before the first sample.
double percentile(std::vector<double> values, double q) {
  return values.empty() ? 0.0 : nearest_rank_quantile(std::move(values), q);
}

}  // namespace

LiveSession::LiveSession(std::string id, std::string map_name, ServerMetrics* metrics)
    : id_(std::move(id)), map_name_(std::move(map_name)), metrics_(metrics) {
  latencies_ms_.reserve(kLatencyWindow);
  compute_ms_.reserve(kLatencyWindow);
}

void LiveSession::scan_received() {
  if (metrics_ != nullptr) metrics_->scans_received.inc();
  const Clock::time_point now = Clock::now();
  std::lock_guard<std::mutex> lock(mutex_);
  ++counts_.scans_received;
  receipts_.push_back(now);
  while (!receipts_.empty() && now - receipts_.front() > kRateWindow) receipts_.pop_front();
}

// Counted with the estimates by status (psoloc_estimates_total{status="REJECTED"}); the
// view keeps showing the last localized estimate.
void LiveSession::scan_rejected() {
  if (metrics_ != nullptr) metrics_->count_estimate(LocalizationStatus::kRejected);
}

void LiveSession::scan_dropped() {
  if (metrics_ != nullptr) metrics_->scans_dropped.inc();
  std::lock_guard<std::mutex> lock(mutex_);
  ++counts_.dropped;
}

void LiveSession::estimate_answered() {
  if (metrics_ != nullptr) metrics_->scans_answered.inc();
  std::lock_guard<std::mutex> lock(mutex_);
  ++counts_.answered;
}

void LiveSession::estimate_ready(std::shared_ptr<const ObservedEstimate> estimate) {
  const LocalizationResult& r = estimate->estimate.result;
  if (metrics_ != nullptr) {
    metrics_->count_estimate(r.status);
    metrics_->compute_seconds.observe(r.compute_ms / 1000.0);
    metrics_->latency_seconds.observe(estimate->latency_ms / 1000.0);
  }
  std::vector<std::shared_ptr<EstimateSubscriber>> to_notify;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (closed_) return;  // a computation that was running when the session closed
    ++counts_.estimates;
    counts_.repeats += static_cast<uint64_t>(std::max(r.repeats, 0));
    if (r.status == LocalizationStatus::kLocalized) {
      ++counts_.localized;
      if (r.has_pose) {
        const bool moved =
            trail_.empty() ||
            std::hypot(r.pose.x - trail_.back().x, r.pose.y - trail_.back().y) >= kTrailStepM ||
            std::fabs(normalize_angle(r.pose.theta - trail_.back().theta)) >= kTrailStepRad;
        if (moved) {
          if (trail_.size() >= kTrailCapacity) {
            // Keep every other pose: the old trail gets coarser, never cut off.
            size_t kept = 0;
            for (size_t i = 0; i < trail_.size(); i += 2) trail_[kept++] = trail_[i];
            trail_.resize(kept);
          }
          trail_.push_back(r.pose);
        }
      }
    }
    if (latencies_ms_.size() < kLatencyWindow) {
      latencies_ms_.push_back(estimate->latency_ms);
      compute_ms_.push_back(r.compute_ms);
    } else {
      latencies_ms_[ring_next_] = estimate->latency_ms;
      compute_ms_[ring_next_] = r.compute_ms;
    }
    ring_next_ = (ring_next_ + 1) % kLatencyWindow;
    latest_ = LiveEstimate{counts_.estimates, std::move(estimate)};
    notify_locked(&to_notify);
  }
  for (const auto& subscriber : to_notify) subscriber->estimate_available();
}

void LiveSession::closed() {
  std::vector<std::shared_ptr<EstimateSubscriber>> to_notify;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (closed_) return;
    closed_ = true;
    notify_locked(&to_notify);
  }
  for (const auto& subscriber : to_notify) subscriber->estimate_available();
}

void LiveSession::notify_locked(std::vector<std::shared_ptr<EstimateSubscriber>>* out) {
  // Gone viewers are pruned here, so the list stays as long as the live ones.
  std::erase_if(subscribers_, [out](const std::weak_ptr<EstimateSubscriber>& weak) {
    std::shared_ptr<EstimateSubscriber> subscriber = weak.lock();
    if (subscriber == nullptr) return true;
    out->push_back(std::move(subscriber));
    return false;
  });
}

bool LiveSession::is_closed() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return closed_;
}

std::optional<LiveEstimate> LiveSession::latest() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return latest_;
}

LiveStats LiveSession::stats() const {
  std::vector<double> latencies;
  std::vector<double> compute;
  LiveStats out;
  const Clock::time_point now = Clock::now();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    out = counts_;
    latencies = latencies_ms_;
    compute = compute_ms_;
    const auto recent = static_cast<double>(
        std::count_if(receipts_.begin(), receipts_.end(),
                      [&](Clock::time_point t) { return now - t <= kRateWindow; }));
    // A young session's rate is over its age (at least 1 s), not the whole window.
    const double window_s = std::clamp(std::chrono::duration<double>(now - opened_).count(), 1.0,
                                       std::chrono::duration<double>(kRateWindow).count());
    out.scans_per_s = recent / window_s;
  }
  if (out.estimates > 0) {
    out.localized_fraction =
        static_cast<double>(out.localized) / static_cast<double>(out.estimates);
  }
  out.latency_p50_ms = percentile(latencies, 0.50);
  out.latency_p99_ms = percentile(latencies, 0.99);
  out.compute_p50_ms = percentile(compute, 0.50);
  return out;
}

std::vector<Pose2> LiveSession::trail() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return trail_;
}

void LiveSession::subscribe(const std::shared_ptr<EstimateSubscriber>& subscriber) {
  std::lock_guard<std::mutex> lock(mutex_);
  subscribers_.push_back(subscriber);
}

void LiveSession::unsubscribe(const EstimateSubscriber* subscriber) {
  std::lock_guard<std::mutex> lock(mutex_);
  std::erase_if(subscribers_, [&](const std::weak_ptr<EstimateSubscriber>& weak) {
    const auto locked = weak.lock();
    return locked == nullptr || locked.get() == subscriber;
  });
}

size_t LiveSession::subscribers() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return subscribers_.size();
}

}  // namespace psoloc
