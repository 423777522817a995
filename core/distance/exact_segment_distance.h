#pragma once

// ExactSegmentDistance: the exact distance to the nearest wall, by point-to-segment
// distance over a bucket grid (SegmentIndex). For an occupancy grid each occupied
// cell is its centre point (not a square), the same convention as the distance
// field's EDT, so the modes agree on grids up to the field's interpolation.

#include <memory>

#include "core/distance/nearest_wall_distance.h"
#include "core/distance/segment_index.h"

namespace psoloc {

class ExactSegmentDistance final : public NearestWallDistance {
 public:
  // Fails on an invalid map or one without walls (a grid without occupied cells).
  static Result<std::unique_ptr<ExactSegmentDistance>> build(const Map& map);

  double distance(const Eigen::Vector2d& p) const override { return index_.distance(p); }
  void distances(std::span<const Eigen::Vector2f> points, std::span<float> out) const override;

  size_t wall_count() const { return index_.segment_count(); }

 private:
  explicit ExactSegmentDistance(SegmentIndex index) : index_(std::move(index)) {}
  SegmentIndex index_;
};

// The walls the exact and equidistant modes measure against: a wall map's walls,
// or a grid's occupied cell centres as zero-length segments. Empty: no walls.
std::vector<Segment> wall_primitives(const Map& map);

}  // namespace psoloc
