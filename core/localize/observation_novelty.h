#pragma once

// ObservationNovelty: how much new information a scan brings (issue 10). Evidence
// from scans taken at the same place is correlated: the same view of the same
// walls, with the same map error, the same person standing in front of them, the
// same bias. A robot standing still for a hundred scans has made one observation,
// not a hundred, and a twin place whose map happens to fit that view slightly
// better must not win by repetition. So each scan counts by how far its viewpoint
// is from every remembered scan's, in the odometry frame: 1 once it is cell_m
// away, 0 for a repeat, in between pro rata. A turn moves the view too: by the
// scan's median range times the angle (what a turn moves its wall points by).
// The evidence of a scan is weighed by its novelty (hypothesis_set.h), and a fix
// needs enough observations (GlobalSearchConfig::evidence_min_scans). This stands
// in for a travel rule (1 m before a fix): it asks for new viewpoints, not metres,
// so a robot in a unique room fixes after a few scans while one standing still
// never adds up evidence by repetition.
// Cost: O(points + memory_scans) per scan.

#include <cstddef>
#include <deque>
#include <vector>

#include <Eigen/Core>

#include "core/geometry/pose2.h"

namespace psoloc {

class ObservationNovelty {
 public:
  // cell_m > 0; memory_scans: how many earlier viewpoints a scan is compared with.
  ObservationNovelty(double cell_m, size_t memory_scans);

  // The novelty in [0, 1] of a scan (wall points in the robot frame) reached from
  // the previous one by `delta` (odometry). A scan without points brings nothing.
  double observe(const std::vector<Eigen::Vector2f>& robot_points, const Pose2& delta);
  void reset();

 private:
  double cell_m_;
  size_t memory_scans_;
  Pose2 pose_;                    // odometry frame
  std::deque<Pose2> viewpoints_;  // the remembered scans' poses (odometry frame)
};

}  // namespace psoloc
