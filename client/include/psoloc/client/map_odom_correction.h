#pragma once

// MapOdomCorrection: the map->odom transform, from psoloc's verified poses only:
// what Session::pose_at() applies to the odometry at control rate, and what the
// ROS bridge publishes as the map->odom TF. For a scan with verified map pose P and odometry
// pose O (odom frame, at that scan's stamp) the correction is C = P * O^-1, so
// C * O(t) is the robot's map pose at any later t, extrapolated by odometry. It is
// held between verified poses: an unverified, lost or ambiguous estimate leaves it
// as it was (its age grows), since a wrong map->odom is worse than an old one.

#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>

#include "psoloc/client/types.h"

namespace psoloc::client {

struct Correction {
  Pose2 map_from_odom;            // C
  double verified_stamp_s = 0.0;  // stamp of the scan whose verified pose made it
  uint64_t sequence = 0;          // that scan's sequence
};

class MapOdomCorrection {
 public:
  // Remembers the odometry of up to `max_pending` scans awaiting their estimate.
  explicit MapOdomCorrection(size_t max_pending = 256);

  // The odometry pose (odom frame) of the scan sent as `sequence`.
  void remember(uint64_t sequence, const Pose2& odom_at_scan);

  // Takes the estimate of a remembered scan: a LOCALIZED one with a pose becomes
  // the correction (returns true); anything else only retires the scan.
  bool on_estimate(const PoseEstimate& estimate);

  const std::optional<Correction>& current() const { return current_; }
  // The robot's map pose from the correction and an odometry pose: C * O.
  std::optional<Pose2> map_pose(const Pose2& odom_pose) const;

  // Forget the correction (global_localization: the old pose is not trusted), and
  // distrust the estimates of the scans up to `through_sequence`: sent before a pose
  // hint or a relocalization, the server may still answer them from the old pose.
  void forget(uint64_t through_sequence = 0);

 private:
  struct Pending {
    uint64_t sequence;
    Pose2 odom;
  };
  size_t max_pending_;
  std::deque<Pending> pending_;  // increasing sequences
  std::optional<Correction> current_;
};

}  // namespace psoloc::client
