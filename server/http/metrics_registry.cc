#include "server/http/metrics_registry.h"

#include <algorithm>
#include <cassert>

namespace psoloc {

namespace {

void atomic_add(std::atomic<double>& target, double delta) {
  double current = target.load(std::memory_order_relaxed);
  while (!target.compare_exchange_weak(current, current + delta, std::memory_order_relaxed)) {
  }
}

}  // namespace

void Gauge::add(double delta) { atomic_add(value_, delta); }

Histogram::Histogram(std::vector<double> upper_bounds)
    : upper_bounds_(std::move(upper_bounds)),
      buckets_(new std::atomic<uint64_t>[upper_bounds_.size() + 1]) {
  assert(std::is_sorted(upper_bounds_.begin(), upper_bounds_.end()));
  for (size_t i = 0; i <= upper_bounds_.size(); ++i) buckets_[i].store(0);
}

void Histogram::observe(double v) {
  // Prometheus buckets are "less than or equal": v lands in the first bound >= v.
  const auto it = std::lower_bound(upper_bounds_.begin(), upper_bounds_.end(), v);
  buckets_[static_cast<size_t>(it - upper_bounds_.begin())].fetch_add(1, std::memory_order_relaxed);
  atomic_add(sum_, v);
}

Histogram::Snapshot Histogram::snapshot() const {
  Snapshot out;
  out.upper_bounds = upper_bounds_;
  uint64_t running = 0;
  for (size_t i = 0; i <= upper_bounds_.size(); ++i) {
    running += buckets_[i].load(std::memory_order_relaxed);
    out.cumulative.push_back(running);
  }
  // Read without a lock: the +Inf bucket is the count so the exposition stays
  // self-consistent even when an observation lands mid-scrape.
  out.count = running;
  out.sum = sum_.load(std::memory_order_relaxed);
  return out;
}

MetricsRegistry::Family& MetricsRegistry::family(const std::string& name, const std::string& help,
                                                 MetricType type) {
  for (const auto& f : families_) {
    if (f->name == name) {
      assert(f->type == type);
      return *f;
    }
  }
  families_.push_back(std::make_unique<Family>(Family{name, help, type, {}, {}, {}, {}}));
  return *families_.back();
}

Counter& MetricsRegistry::counter(const std::string& name, const std::string& help,
                                  const MetricLabels& labels) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto& slot = family(name, help, MetricType::kCounter).counters[labels];
  if (slot == nullptr) slot = std::make_unique<Counter>();
  return *slot;
}

Gauge& MetricsRegistry::gauge(const std::string& name, const std::string& help,
                              const MetricLabels& labels) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto& slot = family(name, help, MetricType::kGauge).gauges[labels];
  if (slot == nullptr) slot = std::make_unique<Gauge>();
  return *slot;
}

Histogram& MetricsRegistry::histogram(const std::string& name, const std::string& help,
                                      const std::vector<double>& upper_bounds,
                                      const MetricLabels& labels) {
  std::lock_guard<std::mutex> lock(mutex_);
  Family& f = family(name, help, MetricType::kHistogram);
  if (f.histograms.empty()) f.upper_bounds = upper_bounds;
  auto& slot = f.histograms[labels];
  if (slot == nullptr) slot = std::make_unique<Histogram>(f.upper_bounds);
  return *slot;
}

std::vector<MetricFamilySnapshot> MetricsRegistry::snapshot() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<MetricFamilySnapshot> out;
  out.reserve(families_.size());
  for (const auto& f : families_) {
    MetricFamilySnapshot family{f->name, f->help, f->type, {}};
    for (const auto& [labels, c] : f->counters) {
      family.samples.push_back({labels, static_cast<double>(c->value()), {}});
    }
    for (const auto& [labels, g] : f->gauges) family.samples.push_back({labels, g->value(), {}});
    for (const auto& [labels, h] : f->histograms) {
      family.samples.push_back({labels, 0.0, h->snapshot()});
    }
    out.push_back(std::move(family));
  }
  return out;
}

}  // namespace psoloc
