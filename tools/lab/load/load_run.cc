#include "tools/lab/load/load_run.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <memory>
#include <mutex>
#include <thread>

#include "tools/lab/load/robot_log.h"
#include "tools/lab/load/send_schedule.h"
#include "tools/lab/load/steady_ns.h"

namespace psoloc {
namespace {

using Clock = std::chrono::steady_clock;

constexpr size_t kMaxErrors = 20;
constexpr double kLateSendMs = 5.0;

// Errors from any thread, the first kMaxErrors kept.
class ErrorLog {
 public:
  void add(std::string message) {
    std::lock_guard lock(mutex_);
    ++count_;
    if (messages_.size() < kMaxErrors) messages_.push_back(std::move(message));
  }
  uint64_t count() const {
    std::lock_guard lock(mutex_);
    return count_;
  }
  std::vector<std::string> messages() const {
    std::lock_guard lock(mutex_);
    return messages_;
  }

 private:
  mutable std::mutex mutex_;
  uint64_t count_ = 0;
  std::vector<std::string> messages_;
};

// One simulated robot. Every per-scan array is allocated and touched before the
// run, so the bookkeeping does not grow the process while it is measured (soak).
struct Robot {
  Robot(RobotLog robot_log, size_t scans)
      : log(std::move(robot_log)),
        capacity(scans),
        sent_at_ns(new std::atomic<int64_t>[scans]()),
        latency_ms(scans, -1.0),
        compute_ms(scans, -1.0) {}

  // On the session's reader thread.
  void on_pose(const client::PoseEstimate& estimate) {
    const int64_t now = to_ns(Clock::now());
    const uint64_t index = estimate.sequence - 1;
    if (estimate.sequence == 0 || index >= capacity ||
        sent_at_ns[index].load(std::memory_order_acquire) == 0) {
      unknown.fetch_add(1, std::memory_order_relaxed);
    } else {
      latency_ms[index] =
          static_cast<double>(now - sent_at_ns[index].load(std::memory_order_acquire)) * 1e-6;
      compute_ms[index] = estimate.compute_ms;
    }
    if (estimate.status == client::LocalizationStatus::kLocalized) {
      localized.fetch_add(1, std::memory_order_relaxed);
    }
    dropped.fetch_add(estimate.dropped, std::memory_order_relaxed);
    answered.fetch_add(1, std::memory_order_release);
  }

  RobotLog log;
  const size_t capacity;
  std::unique_ptr<client::Session> session;
  std::string id;
  std::unique_ptr<std::atomic<int64_t>[]> sent_at_ns;  // by sequence - 1; 0 = not sent
  std::vector<double> latency_ms;                      // by sequence - 1; reader thread
  std::vector<double> compute_ms;                      // by sequence - 1; reader thread
  uint64_t sent = 0;                                   // driver thread
  std::atomic<uint64_t> answered{0};
  std::atomic<uint64_t> dropped{0};
  std::atomic<uint64_t> localized{0};
  std::atomic<uint64_t> unknown{0};  // answers to no known send
};

LoadProgress progress(const std::vector<std::unique_ptr<Robot>>& robots,
                      const std::atomic<uint64_t>& sent, Clock::time_point start) {
  LoadProgress p;
  p.elapsed_s = std::chrono::duration<double>(Clock::now() - start).count();
  p.sent = sent.load(std::memory_order_relaxed);
  for (const auto& robot : robots) {
    p.answered += robot->answered.load(std::memory_order_relaxed);
    p.dropped += robot->dropped.load(std::memory_order_relaxed);
  }
  return p;
}

// Waits until every robot's sends are answered or reported, or the timeout passes.
bool wait_for_answers(const std::vector<std::unique_ptr<Robot>>& robots, double timeout_s) {
  const auto deadline = Clock::now() + std::chrono::duration<double>(timeout_s);
  while (true) {
    bool done = true;
    for (const auto& robot : robots) {
      const uint64_t accounted = robot->answered.load(std::memory_order_acquire) +
                                 robot->dropped.load(std::memory_order_acquire) +
                                 robot->session->stats().coalesced;
      if (accounted < robot->sent) {
        done = false;
        break;
      }
    }
    if (done) return true;
    if (Clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

void close_all(client::Client& client, std::vector<std::unique_ptr<Robot>>& robots) {
  for (auto& robot : robots) {
    if (robot->session == nullptr) continue;
    robot->session->close();  // joins the SDK threads: no callback after this
    (void)client.close_session(robot->id);
  }
}

}  // namespace

bool LoadReport::sustained(double p99_limit_ms) const {
  return latency.count > 0 && latency.p99_ms <= p99_limit_ms && dropped == 0 && coalesced == 0 &&
         lost == 0 && error_count == 0 && counter_mismatches == 0;
}

Result<LoadReport> run_load(client::Client& client, const LoadRunParams& params,
                            const LoadMonitor& monitor) {
  Result<SendSchedule> schedule =
      SendSchedule::create(SendScheduleParams{params.sessions, params.hz, params.duration_s});
  if (!schedule.ok()) return make_error("load: " + schedule.error());
  if (!std::isfinite(params.warmup_s) || params.warmup_s < 0.0) {
    return make_error("load: warmup_s is " + std::to_string(params.warmup_s) + ", must be >= 0");
  }
  if (!(params.answer_timeout_s > 0.0)) return make_error("load: answer_timeout_s must be > 0");
  if (params.map_name.empty()) return make_error("load: map_name is empty");

  // Generate every robot's scans first: nothing is simulated while streaming.
  std::vector<std::unique_ptr<Robot>> robots;
  robots.reserve(params.sessions);
  for (size_t i = 0; i < params.sessions; ++i) {
    Result<RobotLog> log = make_error("no robot");
    if (params.track != nullptr) {
      // Spread evenly over the recorded loop, so the robots see different places.
      const size_t start = i * params.track->scans.size() / params.sessions;
      log = RobotLog::replay(params.track, start, 1.0 / params.hz);
    } else {
      RobotLogParams log_params;
      log_params.seed = params.seed + i;
      log_params.period_s = 1.0 / params.hz;
      log_params.start_step = i * 37;  // spread the robots over the loop
      log = RobotLog::create(log_params);
    }
    if (!log.ok()) return make_error("load: robot " + std::to_string(i) + ": " + log.error());
    robots.push_back(std::make_unique<Robot>(std::move(*log), schedule->scans_per_session()));
  }

  ErrorLog errors;
  for (size_t i = 0; i < robots.size(); ++i) {
    Robot* robot = robots[i].get();
    client::SessionOptions options;
    options.max_queued_poses = 1;  // receipts are taken in the callback; keep memory flat
    options.on_pose = [robot](const client::PoseEstimate& e) { robot->on_pose(e); };
    options.on_state = [robot, &errors](client::SessionState state, const client::Status& why) {
      if (state == client::SessionState::kReconnecting || state == client::SessionState::kFailed) {
        errors.add("session " + robot->id + " " + std::string(client::to_string(state)) + ": " +
                   why.to_string());
      }
    };
    client::SessionConfig config = params.config;
    config.seed(params.seed + i);
    client::StatusOr<std::unique_ptr<client::Session>> session =
        client.start_session(params.map_name, config, std::move(options));
    if (!session.ok()) {
      close_all(client, robots);
      return make_error("load: create session " + std::to_string(i + 1) + " of " +
                        std::to_string(params.sessions) + " on map '" + params.map_name +
                        "': " + session.status().to_string());
    }
    robot->id = (*session)->id();
    robot->session = std::move(*session);
  }

  // A short lead so the first sends are not already late.
  const Clock::time_point start = Clock::now() + std::chrono::milliseconds(50);
  std::atomic<uint64_t> total_sent{0};
  std::mutex monitor_mutex;
  std::condition_variable monitor_cv;
  bool stop_monitor = false;
  std::thread monitor_thread;
  if (monitor && params.monitor_period_s > 0.0) {
    monitor_thread = std::thread([&] {
      const auto period = std::chrono::duration<double>(params.monitor_period_s);
      auto next = start + std::chrono::duration_cast<Clock::duration>(period);
      std::unique_lock lock(monitor_mutex);
      while (!monitor_cv.wait_until(lock, next, [&] { return stop_monitor; })) {
        lock.unlock();
        monitor(progress(robots, total_sent, start));
        lock.lock();
        next += std::chrono::duration_cast<Clock::duration>(period);
      }
    });
  }

  // The driver: one thread, fixed schedule, never waits for answers (open loop).
  double max_lag_ms = 0.0;
  uint64_t late_sends = 0;
  for (size_t j = 0; j < schedule->size(); ++j) {
    const SendEvent event = schedule->event(j);
    const auto target = start + std::chrono::duration_cast<Clock::duration>(
                                    std::chrono::duration<double>(event.offset_s));
    Clock::time_point now = Clock::now();
    if (now < target) {
      std::this_thread::sleep_until(target);
      now = Clock::now();
    }
    const double lag_ms = std::chrono::duration<double, std::milli>(now - target).count();
    max_lag_ms = std::max(max_lag_ms, lag_ms);
    if (lag_ms > kLateSendMs) ++late_sends;
    Robot& robot = *robots[event.session];
    robot.sent_at_ns[robot.sent].store(to_ns(now), std::memory_order_release);
    client::StatusOr<uint64_t> sequence =
        robot.session->send(robot.log.sdk_scan(event.scan), robot.log.sdk_delta(event.scan));
    if (!sequence.ok()) {
      robot.sent_at_ns[robot.sent].store(0, std::memory_order_release);
      errors.add("session " + robot.id + " send of scan " + std::to_string(event.scan) + ": " +
                 sequence.status().to_string());
      continue;
    }
    if (*sequence != robot.sent + 1) {
      errors.add("session " + robot.id + ": send returned sequence " + std::to_string(*sequence) +
                 ", expected " + std::to_string(robot.sent + 1));
    }
    ++robot.sent;
    total_sent.fetch_add(1, std::memory_order_relaxed);
  }

  if (!wait_for_answers(robots, params.answer_timeout_s)) {
    errors.add("not every scan was answered or reported within " +
               std::to_string(params.answer_timeout_s) + " s after the schedule ended");
  }
  const double stream_wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  if (monitor_thread.joinable()) {
    {
      std::lock_guard lock(monitor_mutex);
      stop_monitor = true;
    }
    monitor_cv.notify_all();
    monitor_thread.join();
  }
  if (monitor) monitor(progress(robots, total_sent, start));

  LoadReport report;
  report.sessions = params.sessions;
  report.hz = params.hz;
  report.duration_s = params.duration_s;
  report.warmup_s = params.warmup_s;
  report.max_send_lag_ms = max_lag_ms;
  report.late_sends = late_sends;
  report.stream_wall_s = stream_wall_s;
  std::vector<double> latencies;
  std::vector<double> computes;
  const int64_t measured_from = to_ns(start + std::chrono::duration_cast<Clock::duration>(
                                                  std::chrono::duration<double>(params.warmup_s)));
  for (auto& robot : robots) {
    const client::SessionStats stats = robot->session->stats();
    RobotTally tally;
    tally.session_id = robot->id;
    tally.sent = robot->sent;
    tally.answered = robot->answered.load(std::memory_order_acquire);
    tally.dropped = robot->dropped.load(std::memory_order_acquire);
    tally.coalesced = stats.coalesced;
    tally.reconnects = stats.reconnects;
    tally.localized = robot->localized.load(std::memory_order_acquire);
    const uint64_t accounted = tally.answered + tally.dropped + tally.coalesced;
    tally.lost = accounted < tally.sent ? tally.sent - accounted : 0;
    if (accounted > tally.sent) {
      errors.add("session " + robot->id + ": " + std::to_string(accounted) +
                 " answers and drops for " + std::to_string(tally.sent) + " sends");
    }
    if (const uint64_t unknown = robot->unknown.load(); unknown > 0) {
      errors.add("session " + robot->id + ": " + std::to_string(unknown) +
                 " estimates answer no known send");
    }
    // The server counts an estimate as answered once its write completes, which
    // can be a moment after the client has read it: poll briefly before comparing.
    for (int attempt = 0; attempt < 40 && !tally.counters_match; ++attempt) {
      if (attempt > 0) std::this_thread::sleep_for(std::chrono::milliseconds(50));
      client::StatusOr<client::SessionInfo> info = client.get_session(robot->id);
      if (!info.ok()) {
        errors.add("GetSession " + robot->id + ": " + info.status().to_string());
        break;
      }
      tally.server_scans = info->counters.scans;
      tally.server_answered = info->counters.answered;
      tally.server_dropped = info->counters.dropped;
      tally.counters_match = tally.server_scans == tally.sent - tally.coalesced &&
                             tally.server_answered == tally.answered &&
                             tally.server_dropped == tally.dropped;
    }
    if (!tally.counters_match) ++report.counter_mismatches;
    for (size_t k = 0; k < robot->sent; ++k) {
      if (robot->latency_ms[k] < 0.0) continue;
      if (robot->sent_at_ns[k].load(std::memory_order_acquire) < measured_from) continue;
      latencies.push_back(robot->latency_ms[k]);
      computes.push_back(robot->compute_ms[k]);
    }
    report.sent += tally.sent;
    report.answered += tally.answered;
    report.dropped += tally.dropped;
    report.coalesced += tally.coalesced;
    report.lost += tally.lost;
    report.localized += tally.localized;
    report.robots.push_back(std::move(tally));
  }
  close_all(client, robots);
  report.latency = summarize_latencies(std::move(latencies));
  report.server_compute = summarize_latencies(std::move(computes));
  report.error_count = errors.count();
  report.errors = errors.messages();
  return report;
}

std::string summary_line(const LoadReport& report) {
  char text[512];
  std::snprintf(text, sizeof(text),
                "%zu sessions @ %.2f Hz for %.0f s: sent %llu, answered %llu, dropped %llu, "
                "sdk-coalesced %llu, lost %llu, errors %llu; latency p50 %.2f ms, p99 %.2f ms, "
                "max %.2f ms; server compute p50 %.2f ms; send lag max %.2f ms",
                report.sessions, report.hz, report.duration_s,
                static_cast<unsigned long long>(report.sent),
                static_cast<unsigned long long>(report.answered),
                static_cast<unsigned long long>(report.dropped),
                static_cast<unsigned long long>(report.coalesced),
                static_cast<unsigned long long>(report.lost),
                static_cast<unsigned long long>(report.error_count), report.latency.p50_ms,
                report.latency.p99_ms, report.latency.max_ms, report.server_compute.p50_ms,
                report.max_send_lag_ms);
  return text;
}

}  // namespace psoloc
