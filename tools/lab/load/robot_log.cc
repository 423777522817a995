#include "tools/lab/load/robot_log.h"

#include <string>

#include "core/sim/simulation.h"
#include "remote/remote_localizer.h"

namespace psoloc {

Result<std::shared_ptr<const RobotTrack>> RobotTrack::from_log(const CarmenLog& log) {
  const size_t n = log.scans.size();
  if (n < 2) return make_error("log: " + std::to_string(n) + " scans, needs >= 2 to replay");
  // Loop order: 0, 1, ..., n-1, n-2, ..., 1; then 0 again closes it.
  std::vector<size_t> order;
  order.reserve(2 * n - 2);
  for (size_t i = 0; i < n; ++i) order.push_back(i);
  for (size_t i = n - 2; i >= 1; --i) order.push_back(i);
  auto track = std::make_shared<RobotTrack>();
  track->scans.reserve(order.size());
  track->deltas.reserve(order.size());
  track->sdk_scans.reserve(order.size());
  for (size_t j = 0; j < order.size(); ++j) {
    const LogScan& here = log.scans[order[j]];
    const LogScan& before = log.scans[order[j == 0 ? order.size() - 1 : j - 1]];
    track->deltas.push_back(Pose2::between(before.odometry, here.odometry));
    track->scans.push_back(here.scan);
    track->sdk_scans.push_back(to_client(here.scan));
  }
  return std::shared_ptr<const RobotTrack>(std::move(track));
}

Result<RobotLog> RobotLog::create(const RobotLogParams& params) {
  if (!(params.period_s > 0.0)) {
    return make_error("period_s is " + std::to_string(params.period_s) + ", must be > 0");
  }
  SimulationConfig config;
  // M1..M7 and back to M1: a closed loop; the last scan (M1 again) is dropped so the
  // wrap from the last scan to the first is one ordinary step.
  std::vector<Pose2> path = bundled_m_poses();
  for (size_t i = path.size() - 1; i-- > 0;) path.push_back(path[i]);
  config.path = path;
  config.steps_between = params.steps_between;
  config.pcl_percent = params.lidar_noise_percent;
  config.pcc_percent = params.corner_noise_percent;
  config.seed = params.seed;
  config.step_period_s = params.period_s;
  Result<SimulationResult> sim = run_simulation(config);
  if (!sim.ok()) return make_error("simulated robot: " + sim.error());
  std::vector<LogScan>& steps = sim->log.scans;
  if (steps.size() < 3) return make_error("simulated robot: fewer than 3 scans");
  steps.pop_back();

  auto track = std::make_shared<RobotTrack>();
  for (size_t i = 0; i < steps.size(); ++i) {
    // Odometry noise is off in the simulation, so odometry is the true motion and
    // the loop closes exactly.
    const Pose2& previous = steps[i == 0 ? steps.size() - 1 : i - 1].odometry;
    track->deltas.push_back(Pose2::between(previous, steps[i].odometry));
    track->scans.push_back(steps[i].scan);
    track->sdk_scans.push_back(to_client(steps[i].scan));
  }
  return replay(std::move(track), params.start_step, params.period_s);
}

Result<RobotLog> RobotLog::replay(std::shared_ptr<const RobotTrack> track, size_t start_step,
                                  double period_s) {
  if (!(period_s > 0.0)) {
    return make_error("period_s is " + std::to_string(period_s) + ", must be > 0");
  }
  if (track == nullptr || track->scans.empty()) return make_error("track: no scans");
  RobotLog log;
  log.period_s_ = period_s;
  log.start_ = start_step % track->scans.size();
  log.track_ = std::move(track);
  return log;
}

Scan RobotLog::scan(size_t k) const {
  Scan s = track_->scans[index(k)];
  s.timestamp_s = static_cast<double>(k) * period_s_;
  return s;
}

const client::Scan& RobotLog::sdk_scan(size_t k) {
  current_ = track_->sdk_scans[index(k)];
  current_.timestamp_s = static_cast<double>(k) * period_s_;
  return current_;
}

Pose2 RobotLog::delta(size_t k) const { return k == 0 ? Pose2() : track_->deltas[index(k)]; }

client::OdometryDelta RobotLog::sdk_delta(size_t k) const {
  const Pose2 d = delta(k);
  return client::OdometryDelta{d.x, d.y, d.theta};
}

}  // namespace psoloc
