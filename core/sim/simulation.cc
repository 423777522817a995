#include "core/sim/simulation.h"

#include <cmath>
#include <string>

#include "core/sim/lidar_simulator.h"

namespace psoloc {
namespace {

Status validate_config(const SimulationConfig& c) {
  if (c.path.empty()) return make_error("path is empty");
  for (size_t i = 0; i < c.path.size(); ++i) {
    const Pose2& p = c.path[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.theta)) {
      return make_error("path[" + std::to_string(i) + "] is not finite");
    }
  }
  if (c.steps_between < 0) return make_error("steps_between must be >= 0");
  if (!(c.pcl_percent >= 0.0 && c.pcl_percent < 100.0)) {
    return make_error("pcl_percent must be in [0, 100)");
  }
  if (!(c.pcc_percent >= 0.0 && c.pcc_percent < 100.0)) {
    return make_error("pcc_percent must be in [0, 100)");
  }
  if (c.obstacle != ObstacleKind::kNone &&
      !(c.obstacle_distance_m > 0.0 && std::isfinite(c.obstacle_distance_m))) {
    return make_error("obstacle_distance_m must be > 0");
  }
  if (!std::isfinite(c.start_time_s) || !(c.step_period_s > 0.0)) {
    return make_error("step_period_s must be > 0 and start_time_s finite");
  }
  if (Status s = validate(c.layout); !s.ok()) return s;
  // WallMap validation lives in core/map; a workspace without walls cannot be seen.
  if (c.workspace.walls().empty()) return make_error("workspace has no walls");
  return Status::Ok();
}

// The true poses of every step: the path poses with `between` evenly spaced poses
// (linear in x, y and in the shortest turn) between each consecutive pair.
std::vector<Pose2> expand_path(const std::vector<Pose2>& path, int between,
                               std::vector<size_t>& path_steps) {
  std::vector<Pose2> steps;
  for (size_t i = 0; i < path.size(); ++i) {
    if (i > 0) {
      const Pose2& a = path[i - 1];
      const Pose2& b = path[i];
      const double dtheta = angle_diff(b.theta, a.theta);
      for (int k = 1; k <= between; ++k) {
        const double f = static_cast<double>(k) / static_cast<double>(between + 1);
        steps.push_back(
            {a.x + f * (b.x - a.x), a.y + f * (b.y - a.y), normalize_angle(a.theta + f * dtheta)});
      }
    }
    path_steps.push_back(steps.size());
    steps.push_back(path[i]);
  }
  return steps;
}

}  // namespace

Result<SimulationResult> run_simulation(const SimulationConfig& config) {
  if (Status s = validate_config(config); !s.ok()) return make_error(s.error());

  // Independent streams, so switching obstacles or odometry noise on does not
  // change the corner or LIDAR noise of the same seed.
  Rng master(config.seed);
  Rng corner_rng(master.derive_seed());
  Rng lidar_rng(master.derive_seed());
  Rng odometry_rng(master.derive_seed());

  SimulationResult result;
  result.perturbed_workspace = perturb_corners(config.workspace, config.pcc_percent, corner_rng);
  const RayWorld walls = RayWorld::from_walls(result.perturbed_workspace);
  const std::vector<Pose2> steps =
      expand_path(config.path, config.steps_between, result.path_steps);

  Pose2 odometry = steps.front();
  result.log.scans.reserve(steps.size());
  for (size_t i = 0; i < steps.size(); ++i) {
    const Pose2& truth = steps[i];
    if (i > 0) {
      const Pose2 true_delta = Pose2::between(steps[i - 1], truth);
      odometry = odometry * noisy_odometry_delta(true_delta, config.odometry, odometry_rng);
    }
    RayWorld world = walls;
    add_obstacle(world, config.obstacle, truth, config.obstacle_distance_m);

    LogScan entry;
    entry.index = i;
    entry.timestamp_s = config.start_time_s + static_cast<double>(i) * config.step_period_s;
    entry.scan = simulate_scan(world, truth, config.layout, entry.timestamp_s);
    if (config.pcl_percent > 0.0) {
      perturb_scan(entry.scan, config.pcl_percent, config.lidar_perturbation, lidar_rng);
    }
    entry.odometry = odometry;
    entry.true_pose = truth;
    result.log.scans.push_back(std::move(entry));
    ++result.log.odometry_records;
  }
  return result;
}

}  // namespace psoloc
