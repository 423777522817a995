#include "core/fitness/fitness.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace psoloc {

ScanFitness::ScanFitness(const NearestWallDistance& distance, const SearchSpace* space,
                         FitnessConfig config)
    : distance_(distance),
      field_(dynamic_cast<const DistanceField*>(&distance)),
      space_(space),
      config_(config) {}

void ScanFitness::set_points(std::vector<Eigen::Vector2f> robot_points) {
  points_ = std::move(robot_points);
  if (field_ != nullptr) blocked_ = DistanceField::block_points(points_);
  transformed_.resize(points_.size());
  distances_.resize(points_.size());
}

double ScanFitness::distance_sum(const Pose2& pose) const {
  const float cap = config_.truncate_m > 0.0 ? static_cast<float>(config_.truncate_m)
                                             : std::numeric_limits<float>::infinity();
  if (field_ != nullptr) return field_->transformed_sum(pose.x, pose.y, pose.theta, blocked_, cap);
  // Other modes: transform in float (the lookups are float), then one batch call.
  point_distances(pose, distances_);
  double sum = 0.0;
  for (float d : distances_) sum += std::min(d, cap);
  return sum;
}

void ScanFitness::point_distances(const Pose2& pose, std::span<float> out) const {
  const float c = static_cast<float>(std::cos(pose.theta));
  const float s = static_cast<float>(std::sin(pose.theta));
  const float tx = static_cast<float>(pose.x);
  const float ty = static_cast<float>(pose.y);
  for (size_t i = 0; i < points_.size(); ++i) {
    const Eigen::Vector2f& p = points_[i];
    transformed_[i] = {tx + c * p.x() - s * p.y(), ty + s * p.x() + c * p.y()};
  }
  distance_.distances(transformed_, out);
}

double ScanFitness::evaluate(const Pose2& pose) const {
  if (points_.empty()) return std::numeric_limits<double>::infinity();
  double fitness = distance_sum(pose) / static_cast<double>(points_.size());  // Eq. (3)
  if (space_ != nullptr && !space_->contains(pose.translation())) {
    fitness += config_.outside_penalty_m;
  }
  return fitness;
}

void ScanFitness::evaluate_swarm(const Eigen::Ref<const Eigen::Matrix3Xd>& poses,
                                 std::span<double> out) const {
  assert(out.size() == static_cast<size_t>(poses.cols()));
  for (Eigen::Index k = 0; k < poses.cols(); ++k) {
    out[static_cast<size_t>(k)] = evaluate(Pose2(poses(0, k), poses(1, k), poses(2, k)));
  }
}

std::vector<float> ScanFitness::residuals(const Pose2& pose) const {
  const float cap = config_.truncate_m > 0.0 ? static_cast<float>(config_.truncate_m)
                                             : std::numeric_limits<float>::infinity();
  std::vector<float> out(points_.size());
  point_distances(pose, out);
  for (float& d : out) d = std::min(d, cap);
  return out;
}

std::vector<Eigen::Vector2d> ScanFitness::world_points(const Pose2& pose) const {
  std::vector<Eigen::Vector2d> world;
  world.reserve(points_.size());
  for (const Eigen::Vector2f& p : points_) world.push_back(pose * p.cast<double>());
  return world;
}

}  // namespace psoloc
