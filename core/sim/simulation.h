#pragma once

// The paper's simulation experiment (section 3.2) as a log generator: the robot
// drives a path through a corner-perturbed copy of the workspace (Eq. 4), takes a
// scan with perturbed LIDAR readings (Eq. 5) at each step, and its odometry
// accumulates slip and drift. The localizer is meant to get the *unperturbed* map.
// Deterministic: the same config (seed included) gives the same log, bit for bit.

#include <cstdint>
#include <vector>

#include "core/common/result.h"
#include "core/io/carmen_log.h"
#include "core/map/wall_map.h"
#include "core/sim/bundled_workspace.h"
#include "core/sim/lidar_layout.h"
#include "core/sim/obstacles.h"
#include "core/sim/odometry_noise.h"
#include "core/sim/perturbation.h"

namespace psoloc {

struct SimulationConfig {
  WallMap workspace = bundled_workspace();  // the ground-truth (unperturbed) map
  LidarLayout layout = pepper_lidar_layout();
  std::vector<Pose2> path = bundled_m_poses();  // true poses, world frame
  // Interpolated steps inserted between consecutive path poses (0 = scans only at
  // the path poses, like the paper's M-poses).
  int steps_between = 0;
  double pcl_percent = 0.0;  // LIDAR perturbation, Eq. (5), percent (paper: 1, 5, 10)
  double pcc_percent = 0.0;  // corner perturbation, Eq. (4), percent (paper: 1, 5, 10)
  LidarPerturbation lidar_perturbation = LidarPerturbation::kCartesianEndpoint;
  ObstacleKind obstacle = ObstacleKind::kNone;
  double obstacle_distance_m =
      1.5;                       // near face ahead of the robot at every step (paper: 0.5, 1.5, 3)
  OdometryNoiseParams odometry;  // slip and drift both off by default
  uint64_t seed = 1;
  double start_time_s = 0.0;   // timestamp of the first scan
  double step_period_s = 1.0;  // time between scans
};

struct SimulationResult {
  // One LogScan per step: scan, odometry (starts at the first true pose: the
  // odometry is recalibrated at M1, as in the paper's Table 4) and true_pose.
  CarmenLog log;
  WallMap perturbed_workspace;     // the world the scans were taken in
  std::vector<size_t> path_steps;  // log.scans index of each path pose
};

// Fails, naming the field, on an empty path, non-finite poses, negative
// steps_between, perturbations outside [0, 100), obstacle distance <= 0, or an
// invalid layout / workspace.
Result<SimulationResult> run_simulation(const SimulationConfig& config);

}  // namespace psoloc
