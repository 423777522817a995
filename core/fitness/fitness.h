#pragma once

// ScanFitness: the paper's fitness, Eq. (3): the mean over the measured wall points
// of the distance from the point, transformed by the candidate pose, to the nearest
// wall. The robust variant truncates each distance at `truncate_m`, so clutter and
// obstacles cannot dominate. Lower is better.

#include <Eigen/Core>
#include <span>
#include <vector>

#include "core/distance/distance_field.h"
#include "core/distance/nearest_wall_distance.h"
#include "core/geometry/pose2.h"
#include "core/map/search_space.h"

namespace psoloc {

// Fewer wall points than this cannot pin down three degrees of freedom: no
// localizer judges a pose on fewer.
inline constexpr size_t kMinWallPoints = 3;

struct FitnessConfig {
  // 0 = the paper's plain mean (Eq. 3). > 0: each distance is min(d, truncate_m).
  double truncate_m = 0.0;
  // Added to the fitness of a pose outside the search space, so no optimizer
  // settles outside the building.
  double outside_penalty_m = 1.0;

  bool operator==(const FitnessConfig&) const = default;
};

class ScanFitness {
 public:
  // `distance` and `space` must outlive this object. `space` may be null (no penalty).
  ScanFitness(const NearestWallDistance& distance, const SearchSpace* space, FitnessConfig config);

  // Sets the wall points (robot frame, m) that the next evaluations score.
  void set_points(std::vector<Eigen::Vector2f> robot_points);
  size_t point_count() const { return points_.size(); }
  const std::vector<Eigen::Vector2f>& points() const { return points_; }
  // What this fitness scores against (the pose covariance needs the same terms).
  const NearestWallDistance& distance() const { return distance_; }
  const SearchSpace* space() const { return space_; }
  const FitnessConfig& config() const { return config_; }

  // Eq. (3) at one pose. With no points the fitness is +inf.
  double evaluate(const Pose2& pose) const;
  // The whole swarm in one call: poses is 3 x N (x, y, theta), out has N entries.
  void evaluate_swarm(const Eigen::Ref<const Eigen::Matrix3Xd>& poses, std::span<double> out) const;

  // Each point's distance at one pose, truncated as Eq. (3) sums it, in the points'
  // order: their mean is evaluate() inside the search space (to float precision).
  std::vector<float> residuals(const Pose2& pose) const;

  // The points transformed by pose into the map frame (for rendering and tests).
  std::vector<Eigen::Vector2d> world_points(const Pose2& pose) const;

 private:
  // Sum of (truncated) distances of the points under a pose; the hot loop.
  double distance_sum(const Pose2& pose) const;
  // Each point's distance under a pose (not truncated), through the batch lookup;
  // uses the transformed_ scratch.
  void point_distances(const Pose2& pose, std::span<float> out) const;

  const NearestWallDistance& distance_;
  // The default mode takes the fused, vectorized path (DistanceField::transformed_sum).
  const DistanceField* field_ = nullptr;
  const SearchSpace* space_;
  FitnessConfig config_;
  std::vector<Eigen::Vector2f> points_;
  DistanceField::BlockedPoints blocked_;              // points_ for the fused field loop
  mutable std::vector<Eigen::Vector2f> transformed_;  // scratch, reused across calls
  mutable std::vector<float> distances_;              // scratch
};

}  // namespace psoloc
