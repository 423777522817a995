#include "tools/lab/load/robot_log.h"

#include <string>

#include "core/sim/simulation.h"
#include "remote/remote_localizer.h"

namespace psoloc {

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

  RobotLog log;
  log.period_s_ = params.period_s;
  log.start_ = params.start_step % steps.size();
  for (size_t i = 0; i < steps.size(); ++i) {
    // Odometry noise is off in the simulation, so odometry is the true motion and
    // the loop closes exactly.
    const Pose2& previous = steps[i == 0 ? steps.size() - 1 : i - 1].odometry;
    log.deltas_.push_back(Pose2::between(previous, steps[i].odometry));
    log.scans_.push_back(steps[i].scan);
    log.sdk_scans_.push_back(to_client(steps[i].scan));
  }
  return log;
}

Scan RobotLog::scan(size_t k) const {
  Scan s = scans_[index(k)];
  s.timestamp_s = static_cast<double>(k) * period_s_;
  return s;
}

client::Scan& RobotLog::sdk_scan(size_t k) {
  client::Scan& s = sdk_scans_[index(k)];
  s.timestamp_s = static_cast<double>(k) * period_s_;
  return s;
}

Pose2 RobotLog::delta(size_t k) const { return k == 0 ? Pose2() : deltas_[index(k)]; }

client::OdometryDelta RobotLog::sdk_delta(size_t k) const {
  const Pose2 d = delta(k);
  return client::OdometryDelta{d.x, d.y, d.theta};
}

}  // namespace psoloc
