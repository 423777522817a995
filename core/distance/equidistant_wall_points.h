#pragma once

// EquidistantWallPoints: the paper-faithful nearest-wall distance, Eq. (2): n points
// spread evenly along every wall, corners and endpoints included, no two
// neighbours more than point_spacing_m apart; the distance is to the nearest of
// them (found exactly through a bucket grid, SegmentIndex, which rounds the
// projection onto each candidate wall to its nearest point). It overestimates the
// exact wall distance by at most point_spacing_m / 2. For an occupancy grid the
// points are the occupied cell centres (the spacing is then the grid's).

#include <memory>
#include <vector>

#include "core/distance/nearest_wall_distance.h"
#include "core/distance/segment_index.h"

namespace psoloc {

class EquidistantWallPoints final : public NearestWallDistance {
 public:
  static constexpr size_t kMaxPoints = 50'000'000;

  // Fails on an invalid map, point_spacing_m <= 0, or more than kMaxPoints points.
  static Result<std::unique_ptr<EquidistantWallPoints>> build(const Map& map,
                                                              double point_spacing_m);

  double distance(const Eigen::Vector2d& p) const override { return index_.distance(p); }
  void distances(std::span<const Eigen::Vector2f> points, std::span<float> out) const override;

  // Every point of Eq. (2) (the index does not need them; for tests and rendering).
  const std::vector<Eigen::Vector2d>& points() const { return points_; }

 private:
  EquidistantWallPoints(std::vector<Eigen::Vector2d> points, SegmentIndex index)
      : points_(std::move(points)), index_(std::move(index)) {}
  std::vector<Eigen::Vector2d> points_;
  SegmentIndex index_;
};

// Eq. (2)'s points on one wall: ceil(length / spacing) + 1 evenly spaced points
// from a to b inclusive.
void append_wall_points(const Segment& wall, double spacing_m, std::vector<Eigen::Vector2d>* out);

}  // namespace psoloc
