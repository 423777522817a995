// A reference pose is contradicted by its own scan when the scan, turned about the
// reference position beyond the judge's rotation tolerance, fits the map better.

#include "core/eval/reference_check.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/geometry/angle.h"

namespace psoloc {
namespace {

// Distance to the walls of the room [0, 6] x [0, 4] (inside it).
class RoomDistance final : public NearestWallDistance {
 public:
  double distance(const Eigen::Vector2d& q) const override {
    return std::max(0.0, std::min({q.x(), 6.0 - q.x(), q.y(), 4.0 - q.y()}));
  }
};

// The wall points a 240 deg laser at `pose` sees, in the robot frame.
std::vector<Eigen::Vector2f> scan_at(const Pose2& pose) {
  std::vector<Eigen::Vector2f> points;
  for (double a = -deg_to_rad(120.0); a <= deg_to_rad(120.0); a += deg_to_rad(4.0)) {
    const double c = std::cos(pose.theta + a), s = std::sin(pose.theta + a);
    double t = std::numeric_limits<double>::infinity();
    if (c > 1e-9) t = std::min(t, (6.0 - pose.x) / c);
    if (c < -1e-9) t = std::min(t, -pose.x / c);
    if (s > 1e-9) t = std::min(t, (4.0 - pose.y) / s);
    if (s < -1e-9) t = std::min(t, -pose.y / s);
    points.emplace_back(static_cast<float>(t * std::cos(a)), static_cast<float>(t * std::sin(a)));
  }
  return points;
}

TEST(ReferenceCheck, AReferenceIsContradictedWhenItsHeadingIsOffByMoreThanHalfTheTolerance) {
  const RoomDistance room;
  ScanFitness fitness(room, nullptr, FitnessConfig{});
  const Pose2 truth(2.0, 1.5, 0.3);
  fitness.set_points(scan_at(truth));
  const double tolerance = deg_to_rad(10.0);
  EXPECT_FALSE(reference_contradicted(fitness, truth, tolerance));
  // Turning by more than the tolerance reaches the truth from 20 deg off...
  EXPECT_TRUE(reference_contradicted(
      fitness, Pose2(truth.x, truth.y, truth.theta + deg_to_rad(20.0)), tolerance));
  EXPECT_TRUE(reference_contradicted(
      fitness, Pose2(truth.x, truth.y, truth.theta - deg_to_rad(25.0)), tolerance));
  // ... and comes nearer it from 7 deg off (a turn of 10.5 deg leaves 3.5 deg): in
  // effect a reference is trusted within about half the tolerance, as the blend's
  // spread is.
  EXPECT_TRUE(reference_contradicted(
      fitness, Pose2(truth.x, truth.y, truth.theta + deg_to_rad(7.0)), tolerance));
  EXPECT_FALSE(reference_contradicted(
      fitness, Pose2(truth.x, truth.y, truth.theta + deg_to_rad(3.0)), tolerance));
}

}  // namespace
}  // namespace psoloc
