#pragma once

// RobotLog: one robot's scans for the network benchmarks, prepared before the run
// so producing a scan costs nothing while streaming. Two sources:
//  - create(): a simulated robot driving the bundled workspace's path M1..M7 and
//    back to M1 (core/sim, section 3.2), a closed loop, so a long run cycles through
//    it with continuous odometry. Each robot has its own seed (LIDAR and corner
//    noise) and its own starting point on the loop, so the robots are not in lockstep.
//  - replay(): a recorded log (RobotTrack::from_log, e.g. the raw Intel log) shared
//    by every robot, each starting at its own offset.
// The scans live in a RobotTrack shared by the robots that replay it: 100 robots on
// the Intel log hold one copy of its 13,631 scans, not 100.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "core/common/result.h"
#include "core/geometry/pose2.h"
#include "core/io/carmen_log.h"
#include "core/scan/scan.h"
#include "psoloc/client/types.h"

namespace psoloc {

// A closed loop of scans with the odometry between them: deltas[i] is the motion
// from scan i - 1 to scan i (cyclic: deltas[0] runs from the last scan to the first).
struct RobotTrack {
  std::vector<Scan> scans;
  std::vector<Pose2> deltas;
  std::vector<client::Scan> sdk_scans;  // the same readings, SDK types

  // A recorded log made a closed loop: forward, then back again (the reversed scans
  // with the inverse motions), so the odometry stays continuous across the wrap
  // and a tracking localizer is never kidnapped by the replay itself. Fails on a
  // log with fewer than 2 scans.
  static Result<std::shared_ptr<const RobotTrack>> from_log(const CarmenLog& log);
};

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
  // A simulated robot. Fails naming the field on bad parameters (see SimulationConfig).
  static Result<RobotLog> create(const RobotLogParams& params);
  // A robot replaying `track` from scan start_step (mod its size), one scan per period_s.
  static Result<RobotLog> replay(std::shared_ptr<const RobotTrack> track, size_t start_step,
                                 double period_s);

  size_t loop_size() const { return track_->scans.size(); }
  // The k-th scan the robot sends (k >= 0; cycles the loop), stamped k * period_s.
  // The core and SDK versions hold the same readings.
  Scan scan(size_t k) const;
  const client::Scan& sdk_scan(size_t k);  // stamped copy; valid until the next call
  // The motion from scan k - 1 to scan k in the robot frame at k - 1 (identity for k = 0).
  Pose2 delta(size_t k) const;
  client::OdometryDelta sdk_delta(size_t k) const;

 private:
  RobotLog() = default;
  size_t index(size_t k) const { return (start_ + k) % track_->scans.size(); }

  std::shared_ptr<const RobotTrack> track_;
  client::Scan current_;  // the scan sdk_scan() last returned
  size_t start_ = 0;
  double period_s_ = 0.16;
};

}  // namespace psoloc
