#pragma once

// ALM over a window (AlmConfig::window_scans): the ALM check of section 2.3 applied
// to the motion over the last n scans instead of one. The one-step check lets a
// track disagree with the odometry by just under the margins on every scan; over n
// scans that can add up to n times the margins while every step passes. Here a
// pose must also agree with the odometry composed since the track's pose n scans
// back, within the margins times sqrt(n): independent per-step disagreements of
// up to the margins add up like a random walk, a slip (a turn the scan match
// under-rotates, odometry that stalls and then catches up) adds up linearly.

#include <deque>

#include "core/geometry/pose2.h"
#include "core/localize/alm_check.h"
#include "core/localize/localizer_config.h"

namespace psoloc {

class AlmWindow {
 public:
  // `scans` 0 keeps nothing and passes every pose (the one-step check alone).
  explicit AlmWindow(int scans) : scans_(scans) {}

  void clear() { poses_.clear(); }
  // The odometry of the latest scan, from the scan before: every kept pose's
  // motion since it grows by it. Call once per scan, before check() and push().
  void move(const Pose2& odometry_delta);
  // The track's pose on the latest scan (verified or not): it starts a window.
  void push(const Pose2& pose);
  // `pose` on the latest scan against the oldest kept pose (at most `scans` scans
  // back) and the odometry since, within `config`'s margins times sqrt(scans
  // between). Passes when nothing is kept yet.
  AlmCheckResult check(const Pose2& pose, const AlmConfig& config) const;
  size_t size() const { return poses_.size(); }

 private:
  struct Kept {
    Pose2 pose;          // map frame, on its scan
    Pose2 motion_since;  // odometry from its scan to the latest one
  };
  int scans_;
  std::deque<Kept> poses_;  // oldest first
};

}  // namespace psoloc
