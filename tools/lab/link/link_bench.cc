#include "tools/lab/link/link_bench.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "psoloc/client/se2.h"
#include "remote/client_config.h"
#include "tools/lab/load/robot_log.h"

namespace psoloc {

namespace {

using Clock = std::chrono::steady_clock;

struct Received {
  client::PoseEstimate estimate;
  double at_s = 0.0;  // since the run's start
};

double seconds_since(Clock::time_point start, Clock::time_point t) {
  return std::chrono::duration<double>(t - start).count();
}

double fault_end_s(const LinkFault& fault) { return fault.at_s + fault.duration_s; }

Status check(const LinkBenchParams& params) {
  if (!(params.period_s > 0.0)) return make_error("link: period_s must be > 0");
  if (!(params.clean_s >= 0.0 && params.clean_s < params.run_s)) {
    return make_error("link: clean_s must be in [0, run_s)");
  }
  double previous_end = params.clean_s;
  for (size_t i = 0; i < params.faults.size(); ++i) {
    const LinkFault& fault = params.faults[i];
    const std::string name = "link: faults[" + std::to_string(i) + "]";
    if (!(fault.duration_s > 0.0)) return make_error(name + ".duration_s must be > 0");
    if (fault.at_s < previous_end) {
      return make_error(name + " starts before the clean stretch or the previous fault ends");
    }
    if (fault_end_s(fault) > params.run_s) return make_error(name + " ends after run_s");
    previous_end = fault_end_s(fault);
  }
  return {};
}

}  // namespace

std::string to_string(LinkFault::Kind kind) {
  return kind == LinkFault::Kind::kStall ? "stall" : "drop-out";
}

LinkBenchParams default_link_schedule(bool quick) {
  using Kind = LinkFault::Kind;
  LinkBenchParams params;
  if (quick) {
    params.clean_s = 5.0;
    params.run_s = 34.0;
    params.faults = {{Kind::kStall, 8.0, 0.5},
                     {Kind::kStall, 13.0, 2.0},
                     {Kind::kDropOut, 20.0, 0.1},
                     {Kind::kDropOut, 27.0, 2.0}};
  } else {
    params.clean_s = 10.0;
    params.run_s = 90.0;
    params.faults = {{Kind::kStall, 20.0, 0.5},   {Kind::kStall, 30.0, 1.0},
                     {Kind::kStall, 40.0, 3.0},   {Kind::kDropOut, 55.0, 0.1},
                     {Kind::kDropOut, 68.0, 2.0}, {Kind::kDropOut, 80.0, 3.0}};
  }
  return params;
}

Result<LinkBenchReport> run_link_bench(const std::string& server_address,
                                       const LinkBenchParams& params) {
  if (Status ok = check(params); !ok.ok()) return make_error(ok.error());
  Result<std::unique_ptr<LinkProxy>> proxy = LinkProxy::start(server_address, params.seed);
  if (!proxy.ok()) return make_error("link: proxy: " + proxy.error());
  client::ClientOptions client_options;
  client_options.address = (*proxy)->address();
  client::StatusOr<std::unique_ptr<client::Client>> client = client::Client::create(client_options);
  if (!client.ok()) return make_error("link: client: " + client.status().to_string());

  RobotLogParams robot_params;
  robot_params.seed = params.seed;
  robot_params.period_s = params.period_s;
  Result<RobotLog> robot = RobotLog::create(robot_params);
  if (!robot.ok()) return make_error("link: robot: " + robot.error());

  std::mutex mutex;
  std::vector<Received> received;
  Clock::time_point start;
  client::SessionOptions options;
  options.on_pose = [&](const client::PoseEstimate& estimate) {
    const Clock::time_point now = Clock::now();
    std::lock_guard<std::mutex> lock(mutex);
    received.push_back({estimate, seconds_since(start, now)});
  };
  LocalizerConfig config = params.config;
  config.seed = params.seed;
  client::StatusOr<std::unique_ptr<client::Session>> session =
      (*client)->start_session(params.map_name, to_client(config), std::move(options));
  if (!session.ok()) {
    return make_error("link: create session on map '" + params.map_name +
                      "': " + session.status().to_string());
  }

  // The robot's loop: one scan per period, whatever the link does; faults and the
  // delay are switched at their times.
  std::vector<double> sent_at_s;                  // by send index k
  std::vector<client::OdometryDelta> deltas;      // by k
  std::map<uint64_t, size_t> index_of_sequence;   // SDK sequence -> k
  std::vector<std::optional<double>> pose_age_s;  // pose_at()'s age after send k
  start = Clock::now();
  bool delayed = false;
  size_t next_fault = 0;
  const size_t scans = static_cast<size_t>(params.run_s / params.period_s);
  for (size_t k = 0; k < scans; ++k) {
    std::this_thread::sleep_until(start + std::chrono::duration_cast<Clock::duration>(
                                              std::chrono::duration<double>(k * params.period_s)));
    const double now_s = seconds_since(start, Clock::now());
    if (!delayed && now_s >= params.clean_s) {
      (*proxy)->set_delay(params.delay);
      delayed = true;
    }
    while (next_fault < params.faults.size() && now_s >= params.faults[next_fault].at_s) {
      const LinkFault& fault = params.faults[next_fault++];
      const auto duration =
          std::chrono::milliseconds(static_cast<int64_t>(std::llround(fault.duration_s * 1000.0)));
      if (fault.kind == LinkFault::Kind::kDropOut) (*proxy)->cut();
      (*proxy)->stall(duration);
    }
    const client::OdometryDelta delta = robot->sdk_delta(k);
    client::StatusOr<uint64_t> sequence = (*session)->send(robot->sdk_scan(k), delta);
    if (!sequence.ok()) {
      return make_error("link: send scan " + std::to_string(k) + ": " +
                        sequence.status().to_string());
    }
    index_of_sequence[*sequence] = k;
    sent_at_s.push_back(seconds_since(start, Clock::now()));
    deltas.push_back(delta);
    const std::optional<client::PoseNow> now = (*session)->pose_at();
    pose_age_s.push_back(now ? std::optional<double>(now->age_s) : std::nullopt);
  }
  const client::Status drained = (*session)->drain(
      std::chrono::milliseconds(static_cast<int64_t>(params.drain_timeout_s * 1000.0)));
  LinkBenchReport report;
  report.wall_s = seconds_since(start, Clock::now());
  const client::SessionStats stats = (*session)->stats();
  (*session)->close();
  (void)(*client)->close_session((*session)->id());
  if (!drained.ok()) return make_error("link: drain: " + drained.to_string());

  std::vector<Received> answers;
  {
    std::lock_guard<std::mutex> lock(mutex);
    answers = received;
  }
  report.scans_sent = sent_at_s.size();
  report.estimates = answers.size();
  report.coalesced = stats.coalesced;
  report.reconnects = stats.reconnects;

  auto near_a_fault = [&](double t_s) {
    for (const LinkFault& fault : params.faults) {
      if (t_s >= fault.at_s - kLinkFaultMarginBeforeS &&
          t_s < fault_end_s(fault) + kLinkFaultMarginAfterS) {
        return true;
      }
    }
    return false;
  };
  std::vector<double> clean_ms, impaired_ms, all_ms;
  for (const Received& answer : answers) {
    report.server_dropped += answer.estimate.dropped;
    if (answer.estimate.status == client::LocalizationStatus::kLocalized) ++report.localized;
    const auto k = index_of_sequence.find(answer.estimate.sequence);
    if (k == index_of_sequence.end()) continue;
    const double sent_s = sent_at_s[k->second];
    const double latency_ms = (answer.at_s - sent_s) * 1000.0;
    all_ms.push_back(latency_ms);
    if (sent_s < params.clean_s) {
      clean_ms.push_back(latency_ms);
    } else if (!near_a_fault(sent_s)) {
      impaired_ms.push_back(latency_ms);
    }
  }
  report.clean = summarize_latencies(clean_ms);
  report.impaired = summarize_latencies(impaired_ms);
  report.all = summarize_latencies(all_ms);

  // A verified pose and the send index of its scan.
  struct Verified {
    size_t k;
    client::Pose2 pose;
  };
  auto verified = [&](const Received& answer) -> std::optional<Verified> {
    if (answer.estimate.status != client::LocalizationStatus::kLocalized ||
        !answer.estimate.has_pose) {
      return std::nullopt;
    }
    const auto k = index_of_sequence.find(answer.estimate.sequence);
    if (k == index_of_sequence.end()) return std::nullopt;
    return Verified{k->second, answer.estimate.pose};
  };
  for (size_t f = 0; f < params.faults.size(); ++f) {
    const LinkFault& fault = params.faults[f];
    const double end_s = fault_end_s(fault);
    const double next_start_s =
        f + 1 < params.faults.size() ? params.faults[f + 1].at_s : report.wall_s + 1.0;
    FaultOutcome outcome;
    outcome.fault = fault;
    for (const double t : sent_at_s) outcome.scans_sent += t >= fault.at_s && t < end_s ? 1 : 0;
    std::optional<Verified> before, after;
    bool first_after = true;
    for (const Received& answer : answers) {
      if (answer.at_s >= fault.at_s && answer.at_s < next_start_s &&
          answer.estimate.status == client::LocalizationStatus::kNeedMoreData) {
        outcome.global_search_after = true;
      }
      if (answer.at_s >= end_s && answer.at_s < next_start_s && first_after) {
        outcome.recover_s = answer.at_s - end_s;
        first_after = false;
      }
      const std::optional<Verified> v = verified(answer);
      if (!v) continue;
      if (sent_at_s[v->k] < fault.at_s) before = v;
      if (!after && sent_at_s[v->k] >= end_s && answer.at_s < next_start_s) after = v;
    }
    for (const Received& answer : answers) {
      if (answer.at_s < end_s || answer.at_s >= next_start_s || !answer.estimate.has_pose) continue;
      outcome.resumed_localized = answer.estimate.status == client::LocalizationStatus::kLocalized;
      break;
    }
    const double window_end_s = end_s + std::max(outcome.recover_s, 0.0);
    outcome.pose_at_throughout = true;
    for (size_t k = 0; k < sent_at_s.size(); ++k) {
      if (sent_at_s[k] < fault.at_s || sent_at_s[k] > window_end_s) continue;
      if (!pose_age_s[k]) {
        outcome.pose_at_throughout = false;
        continue;
      }
      outcome.max_pose_age_s = std::max(outcome.max_pose_age_s, *pose_age_s[k]);
    }
    if (before && after && after->k > before->k) {
      client::Pose2 predicted = before->pose;
      for (size_t k = before->k + 1; k <= after->k; ++k) {
        predicted = client::compose(predicted, client::to_pose(deltas[k]));
      }
      outcome.odometry_gap_m = std::hypot(predicted.x - after->pose.x, predicted.y - after->pose.y);
    }
    report.faults.push_back(outcome);
  }
  return report;
}

}  // namespace psoloc
