#include "core/localize/likelihood_field_model.h"

#include <algorithm>
#include <cmath>

namespace psoloc {

LikelihoodFieldModel::LikelihoodFieldModel(const NearestWallDistance& distance,
                                           LikelihoodFieldParams params)
    : distance_(distance), params_(params) {}

void LikelihoodFieldModel::set_points(std::vector<Eigen::Vector2f> robot_points) {
  points_ = std::move(robot_points);
  world_.resize(points_.size());
  distances_.resize(points_.size());
}

double LikelihoodFieldModel::weight(const Pose2& pose) const {
  const auto c = static_cast<float>(std::cos(pose.theta));
  const auto s = static_cast<float>(std::sin(pose.theta));
  const auto tx = static_cast<float>(pose.x);
  const auto ty = static_cast<float>(pose.y);
  for (size_t i = 0; i < points_.size(); ++i) {
    const Eigen::Vector2f& p = points_[i];
    world_[i] = {tx + c * p.x() - s * p.y(), ty + s * p.x() + c * p.y()};
  }
  distance_.distances(world_, distances_);
  const double inv_two_var = 1.0 / (2.0 * params_.sigma_hit_m * params_.sigma_hit_m);
  const double rand_term = params_.z_rand / params_.range_max_m;
  double p = 1.0;
  for (float d : distances_) {
    const double z =
        std::isfinite(d) ? std::min<double>(d, params_.max_dist_m) : params_.max_dist_m;
    const double pz = params_.z_hit * std::exp(-z * z * inv_two_var) + rand_term;
    p += pz * pz * pz;
  }
  return p;
}

}  // namespace psoloc
