#pragma once

// The likelihood-field range sensor model (Probabilistic Robotics Table 6.3) in
// nav2_amcl's form: for each selected beam endpoint, z = distance to the nearest
// wall (capped at max_dist), pz = z_hit * exp(-z^2 / (2 sigma^2)) + z_rand / range_max,
// and the pose weight is 1 + sum pz^3 (amcl's ad-hoc cube, which flattens the
// over-confidence of treating beams as independent).

#include <Eigen/Core>
#include <vector>

#include "core/distance/nearest_wall_distance.h"
#include "core/geometry/pose2.h"

namespace psoloc {

struct LikelihoodFieldParams {
  double sigma_hit_m = 0.2;
  double z_hit = 0.5;
  double z_rand = 0.5;
  double max_dist_m = 2.0;    // distances beyond this count as this
  double range_max_m = 30.0;  // the laser's range, for the z_rand term
};

class LikelihoodFieldModel {
 public:
  // `distance` must outlive the model.
  LikelihoodFieldModel(const NearestWallDistance& distance, LikelihoodFieldParams params);

  // Sets the beam endpoints (robot frame, m) that weigh the poses.
  void set_points(std::vector<Eigen::Vector2f> robot_points);
  size_t point_count() const { return points_.size(); }

  // The (unnormalised) weight of one pose. O(points).
  double weight(const Pose2& pose) const;

 private:
  const NearestWallDistance& distance_;
  LikelihoodFieldParams params_;
  std::vector<Eigen::Vector2f> points_;
  mutable std::vector<Eigen::Vector2f> world_;  // scratch
  mutable std::vector<float> distances_;        // scratch
};

}  // namespace psoloc
