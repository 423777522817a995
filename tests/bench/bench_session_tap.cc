// The cost of the operator's view on the localization path: one scan through a real
// Session (worker strand, coalescing slot, sink acknowledgement) with a localizer that
// returns at once, so only the session machinery is timed. Modes (the argument):
//   0  no tap (psoloc-server without --http)
//   1  the HTTP port's tap (LiveSession: counters, latency window, trail, metrics)
//   2  the tap and a viewer that never takes its messages (a stuck or slow viewer)
//   3  the tap and a viewer that pulls and serializes every estimate on its own thread
// A real scan is ~0.5 ms (tracking, Intel) to tens of ms (global search): compare the
// difference between the modes with that.

#include <benchmark/benchmark.h>

#include <atomic>
#include <boost/asio/executor_work_guard.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/thread_pool.hpp>
#include <condition_variable>
#include <mutex>
#include <thread>

#include <spdlog/spdlog.h>

#include "server/http/api_json.h"
#include "server/http/live_session.h"
#include "server/http/server_metrics.h"
#include "server/session/session.h"

namespace psoloc {
namespace {

class InstantLocalizer : public Localizer {
 public:
  LocalizationResult process(const Scan& /*scan*/, const Pose2& delta) override {
    pose_ = pose_ * delta;
    LocalizationResult r;
    r.status = LocalizationStatus::kLocalized;
    r.has_pose = true;
    r.pose = pose_;
    r.compute_ms = 0.001;
    return r;
  }
  void reset() override {}

 private:
  Pose2 pose_;
};

// Acknowledges each estimate at once and lets the benchmark wait for it.
class AckSink : public EstimateSink {
 public:
  std::weak_ptr<Session> session;
  bool deliver(const Estimate& /*estimate*/) override {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      ++delivered_;
    }
    changed_.notify_all();
    if (auto s = session.lock()) s->delivered(true);
    return true;
  }
  void finish(const grpc::Status& /*status*/) override {}
  void wait_for(uint64_t n) {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [&] { return delivered_ >= n; });
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  uint64_t delivered_ = 0;
};

// What StreamViewer does when told: one flag, one post to its own executor.
class Viewer : public EstimateSubscriber, public std::enable_shared_from_this<Viewer> {
 public:
  Viewer(boost::asio::io_context& io, std::shared_ptr<LiveSession> live)
      : io_(io), live_(std::move(live)) {}
  void estimate_available() override {
    if (notified_.exchange(true)) return;
    boost::asio::post(io_, [self = shared_from_this()] {
      self->notified_.store(false);
      if (auto latest = self->live_->latest()) {
        benchmark::DoNotOptimize(estimate_message("id", *latest, 0, self->live_->stats()));
      }
    });
  }

 private:
  boost::asio::io_context& io_;
  std::shared_ptr<LiveSession> live_;
  std::atomic<bool> notified_{false};
};

Scan scan_360() {
  Scan scan;
  Laser laser;
  laser.angle_min_rad = -M_PI;
  laser.angle_increment_rad = 2.0 * M_PI / 360.0;
  laser.range_min_m = 0.1;
  laser.range_max_m = 10.0;
  laser.ranges_m.assign(360, 3.0F);
  scan.lasers.push_back(laser);
  return scan;
}

void BM_SessionScanThroughTap(benchmark::State& state) {
  spdlog::set_level(spdlog::level::warn);  // no attach / close lines in the table
  const int64_t mode = state.range(0);
  boost::asio::thread_pool pool(1);
  ServerMetrics metrics("bench", "bench");
  std::shared_ptr<LiveSession> live =
      mode == 0 ? nullptr : std::make_shared<LiveSession>("id", "map", &metrics);
  boost::asio::io_context viewer_io;  // mode 2: never run; mode 3: run on a thread
  auto guard = boost::asio::make_work_guard(viewer_io);
  std::thread viewer_thread;
  std::shared_ptr<Viewer> viewer;
  if (mode >= 2) {
    viewer = std::make_shared<Viewer>(viewer_io, live);
    live->subscribe(viewer);
    if (mode == 3) viewer_thread = std::thread([&] { viewer_io.run(); });
  }
  auto session =
      std::make_shared<Session>("id", "map", LocalizerConfig{},
                                std::make_unique<InstantLocalizer>(), pool.get_executor(), live);
  auto sink = std::make_shared<AckSink>();
  sink->session = session;
  (void)session->attach(sink);
  const Scan scan = scan_360();
  uint64_t n = 0;
  for (auto _ : state) {
    session->submit(ScanRequest{++n, static_cast<double>(n), scan, Pose2(0.01, 0, 0.001), {}, {}});
    sink->wait_for(n);
  }
  session->close(grpc::Status::OK);
  guard.reset();
  viewer_io.stop();
  if (viewer_thread.joinable()) viewer_thread.join();
  pool.join();
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SessionScanThroughTap)->Arg(0)->Arg(1)->Arg(2)->Arg(3)->UseRealTime();

// The tap's own work per scan, on one thread (what the session's strand pays): the
// calls of one scan's life and the hand-over of its estimate, with 0 or 1 (stuck)
// viewer. Argument: viewers.
void BM_TapCallsPerScan(benchmark::State& state) {
  ServerMetrics metrics("bench", "bench");
  auto live = std::make_shared<LiveSession>("id", "map", &metrics);
  boost::asio::io_context stuck;  // never run: the viewer is told once, then only flagged
  auto viewer = std::make_shared<Viewer>(stuck, live);
  if (state.range(0) > 0) live->subscribe(viewer);
  const Scan scan = scan_360();
  double x = 0.0;
  for (auto _ : state) {
    Scan copy = scan;  // BM_ScanCopy's cost: the session moves its own scan instead
    live->scan_received();
    auto observed = std::make_shared<ObservedEstimate>();
    observed->estimate.result.status = LocalizationStatus::kLocalized;
    observed->estimate.result.has_pose = true;
    observed->estimate.result.pose = Pose2(x += 0.01, 0.0, 0.0);
    observed->scan = std::move(copy);
    observed->latency_ms = 1.0;
    live->estimate_ready(std::move(observed));
    live->estimate_answered();
  }
}
BENCHMARK(BM_TapCallsPerScan)->Arg(0)->Arg(1);

// The baseline to subtract from BM_TapCallsPerScan: copying the 360-beam scan.
void BM_ScanCopy(benchmark::State& state) {
  const Scan scan = scan_360();
  for (auto _ : state) {
    Scan copy = scan;
    benchmark::DoNotOptimize(copy.lasers.data());
  }
}
BENCHMARK(BM_ScanCopy);

}  // namespace
}  // namespace psoloc
