#pragma once

// RobotLog: one simulated robot's scans for the network benchmarks, generated
// before the run so producing a scan costs nothing while streaming. The robot
// drives the bundled workspace's path M1..M7 and back to M1 (core/sim, section
// 3.2), a closed loop, so a long run cycles through it with continuous odometry.
// Each robot has its own seed (LIDAR and corner noise) and its own starting point
// on the loop, so the robots are not in lockstep.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/common/result.h"
#include "core/geometry/pose2.h"
#include "core/scan/scan.h"
#include "psoloc/client/types.h"

namespace psoloc {

struct RobotLogParams {
  uint64_t seed = 1;                // noise of the simulated LIDAR and workspace corners
  int steps_between = 9;            // interpolated scans between path poses (~0.1 m apart)
  double lidar_noise_percent = 1;   // Eq. (5), percent
  double corner_noise_percent = 1;  // Eq. (4), percent
  double period_s = 0.16;           // s between scans (6.25 Hz), for the timestamps
  size_t start_step = 0;            // where on the loop the robot starts (mod loop size)
};

class RobotLog {
 public:
  // Fails naming the field on bad parameters (see SimulationConfig).
  static Result<RobotLog> create(const RobotLogParams& params);

  size_t loop_size() const { return scans_.size(); }
  // The k-th scan the robot sends (k >= 0; cycles the loop), stamped k * period_s.
  // The core and SDK versions hold the same readings.
  Scan scan(size_t k) const;
  client::Scan& sdk_scan(size_t k);  // stamped in place; valid until the next call
  // The motion from scan k - 1 to scan k in the robot frame at k - 1 (identity for k = 0).
  Pose2 delta(size_t k) const;
  client::OdometryDelta sdk_delta(size_t k) const;

 private:
  RobotLog() = default;
  size_t index(size_t k) const { return (start_ + k) % scans_.size(); }

  std::vector<Scan> scans_;
  std::vector<Pose2> deltas_;  // deltas_[i]: loop step i-1 -> i (cyclic)
  std::vector<client::Scan> sdk_scans_;
  size_t start_ = 0;
  double period_s_ = 0.16;
};

}  // namespace psoloc
