#pragma once

// OdometryBuffer: the odometry poses of the last seconds (from nav_msgs/Odometry or
// TF odom->base), so each scan gets the odometry pose at its own stamp. Between two
// samples the pose is interpolated (linear in x, y; shortest arc in theta); it is
// never extrapolated: a scan newer than the newest sample waits for the next one.

#include <cstddef>
#include <deque>
#include <optional>

#include "psoloc/client/types.h"

namespace psoloc::bridge {

enum class OdometryLookup {
  kReady,   // the pose at the stamp is known
  kNotYet,  // the stamp is newer than the newest sample: ask again later
  kTooOld,  // the stamp is older than every kept sample: it will never be known
};

struct OdometryAt {
  OdometryLookup result = OdometryLookup::kNotYet;
  client::Pose2 pose;  // odom frame; set when kReady
};

class OdometryBuffer {
 public:
  // Keeps samples spanning at least `history_s` seconds behind the newest.
  explicit OdometryBuffer(double history_s);

  // Adds the odometry pose at `stamp_s`. Returns false (sample ignored) for a
  // non-finite pose or a stamp older than the newest sample (out of order); an
  // equal stamp replaces the newest.
  bool add(double stamp_s, const client::Pose2& odom_pose);

  OdometryAt at(double stamp_s) const;

  bool empty() const { return samples_.empty(); }
  void clear() { samples_.clear(); }

 private:
  struct Sample {
    double stamp_s;
    client::Pose2 pose;
  };
  double history_s_;
  std::deque<Sample> samples_;
};

}  // namespace psoloc::bridge
