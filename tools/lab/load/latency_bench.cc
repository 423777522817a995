#include "tools/lab/load/latency_bench.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <memory>

#include "core/localize/make_localizer.h"
#include "core/sim/bundled_workspace.h"
#include "remote/client_config.h"
#include "tools/lab/load/robot_log.h"
#include "tools/lab/load/steady_ns.h"

namespace psoloc {
namespace {

using Clock = std::chrono::steady_clock;

bool same_pose(const Pose2& a, const client::Pose2& b) {
  return std::abs(a.x - b.x) <= 1e-9 && std::abs(a.y - b.y) <= 1e-9 &&
         std::abs(a.theta - b.theta) <= 1e-9;
}

std::string status_name(client::LocalizationStatus status) {
  return std::string(client::to_string(status));
}

client::LocalizationStatus to_client(LocalizationStatus status) {
  switch (status) {
    case LocalizationStatus::kNeedMoreData:
      return client::LocalizationStatus::kNeedMoreData;
    case LocalizationStatus::kLocalized:
      return client::LocalizationStatus::kLocalized;
    case LocalizationStatus::kUnverified:
      return client::LocalizationStatus::kUnverified;
    case LocalizationStatus::kLost:
      return client::LocalizationStatus::kLost;
    case LocalizationStatus::kAmbiguous:
      return client::LocalizationStatus::kAmbiguous;
    case LocalizationStatus::kRejected:
      return client::LocalizationStatus::kRejected;
  }
  return client::LocalizationStatus::kUnspecified;
}

bool same_result(const LocalizationResult& offline, const client::PoseEstimate& remote) {
  if (to_client(offline.status) != remote.status || offline.has_pose != remote.has_pose) {
    return false;
  }
  return !offline.has_pose || same_pose(offline.pose, remote.pose);
}

}  // namespace

Result<LatencyBenchReport> run_latency_bench(client::Client& client,
                                             const LatencyBenchParams& params) {
  if (params.scans == 0) return make_error("latency: scans is 0, must be >= 1");
  if (params.map_name.empty()) return make_error("latency: map_name is empty");
  if (!(params.answer_timeout_s > 0.0)) return make_error("latency: answer_timeout_s must be > 0");
  LocalizerConfig config = params.config;
  config.seed = params.seed;
  RobotLogParams log_params;
  log_params.seed = params.seed;
  Result<RobotLog> robot = RobotLog::create(log_params);
  if (!robot.ok()) return make_error("latency: " + robot.error());

  LatencyBenchReport report;
  report.rows.resize(params.scans);

  // Offline: the core Localizer on the same scans, timed around process().
  Result<std::unique_ptr<Localizer>> localizer = make_localizer(Map(bundled_workspace()), config);
  if (!localizer.ok()) return make_error("latency: offline localizer: " + localizer.error());
  std::vector<LocalizationResult> offline(params.scans);
  for (size_t k = 0; k < params.scans; ++k) {
    const Scan scan = robot->scan(k);
    const Pose2 delta = robot->delta(k);
    const Clock::time_point t0 = Clock::now();
    offline[k] = (*localizer)->process(scan, delta);
    report.rows[k].offline_ms =
        std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    report.rows[k].index = k;
  }

  // Over the wire, lockstep: one scan in flight, so every scan is computed (no
  // coalescing) and the server does exactly the offline run's work.
  std::atomic<int64_t> received_ns{0};
  client::SessionOptions options;
  options.on_pose = [&](const client::PoseEstimate&) {
    received_ns.store(to_ns(Clock::now()), std::memory_order_release);
  };
  client::StatusOr<std::unique_ptr<client::Session>> session =
      client.start_session(params.map_name, to_client(config), std::move(options));
  if (!session.ok()) {
    return make_error("latency: create session on map '" + params.map_name +
                      "': " + session.status().to_string());
  }
  const auto timeout =
      std::chrono::milliseconds(static_cast<int64_t>(params.answer_timeout_s * 1000.0));
  Status failure;
  for (size_t k = 0; k < params.scans && failure.ok(); ++k) {
    const client::Scan& scan = robot->sdk_scan(k);
    const client::OdometryDelta delta = robot->sdk_delta(k);
    const Clock::time_point t0 = Clock::now();
    client::StatusOr<uint64_t> sequence = (*session)->send(scan, delta);
    if (!sequence.ok()) {
      failure = make_error("latency: send scan " + std::to_string(k) + ": " +
                           sequence.status().to_string());
      break;
    }
    while (true) {
      client::StatusOr<client::PoseEstimate> estimate = (*session)->next_pose(timeout);
      if (!estimate.ok()) {
        failure = make_error("latency: estimate of scan " + std::to_string(k) + ": " +
                             estimate.status().to_string());
        break;
      }
      if (estimate->sequence < *sequence) continue;  // a leftover; lockstep has none
      // The callback ran before next_pose() returned this estimate.
      const int64_t at = received_ns.load(std::memory_order_acquire);
      LatencyRow& row = report.rows[k];
      row.latency_ms = static_cast<double>(at - to_ns(t0)) * 1e-6;
      row.server_compute_ms = estimate->compute_ms;
      row.status = status_name(estimate->status);
      row.same_as_offline = estimate->sequence == *sequence && same_result(offline[k], *estimate);
      if (!row.same_as_offline) ++report.mismatches;
      break;
    }
  }
  (*session)->close();
  (void)client.close_session((*session)->id());
  if (!failure.ok()) return make_error(failure.error());

  std::vector<double> latency, offline_ms, compute;
  for (const LatencyRow& row : report.rows) {
    latency.push_back(row.latency_ms);
    offline_ms.push_back(row.offline_ms);
    compute.push_back(row.server_compute_ms);
  }
  report.latency = summarize_latencies(std::move(latency));
  report.offline = summarize_latencies(std::move(offline_ms));
  report.server_compute = summarize_latencies(std::move(compute));
  report.p50_gap_ms = report.latency.p50_ms - report.offline.p50_ms;
  return report;
}

}  // namespace psoloc
