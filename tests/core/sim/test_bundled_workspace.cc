#include "core/sim/bundled_workspace.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>

#include "core/map/segment.h"
#include "core/map/wall_map.h"
#include "core/scan/beam_selection.h"
#include "core/sim/lidar_layout.h"
#include "core/sim/lidar_simulator.h"

namespace psoloc {
namespace {

double nearest_wall(const WallMap& map, const Eigen::Vector2d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const Segment& s : map.walls()) best = std::min(best, distance_to_segment(p, s));
  return best;
}

// Eq. (3) with exact distances: mean distance of the scan's wall points, placed at
// `pose`, to the nearest wall.
double fitness(const WallMap& map, const std::vector<Eigen::Vector2f>& points, const Pose2& pose) {
  double sum = 0.0;
  for (const Eigen::Vector2f& p : points) sum += nearest_wall(map, pose * p.cast<double>());
  return sum / static_cast<double>(points.size());
}

// The paper's beam selection for Pepper (section 3.3): central 11 beams, < 3.5 m.
std::vector<Eigen::Vector2f> pepper_points(const WallMap& map, const Pose2& pose) {
  const Scan scan = simulate_scan(RayWorld::from_walls(map), pose, pepper_lidar_layout());
  BeamSelection selection;
  selection.central_beams = 11;
  selection.max_usable_range_m = 3.5;
  return select_wall_points(scan, selection);
}

TEST(BundledWorkspace, IsAValidFourByThreePointTwoRoom) {
  const WallMap map = bundled_workspace();
  ASSERT_TRUE(validate(map).ok()) << validate(map).error();
  const auto [lo, hi] = map.bounds();
  EXPECT_NEAR(lo.x(), 0.0, 1e-12);
  EXPECT_NEAR(lo.y(), 0.0, 1e-12);
  EXPECT_NEAR(hi.x(), 4.0, 1e-12);
  EXPECT_NEAR(hi.y(), 3.2, 1e-12);
  EXPECT_GE(map.polygons[0].size(), 8u);  // not a plain rectangle
}

TEST(BundledWorkspace, MPosesAreInsideAndClearOfWalls) {
  const WallMap map = bundled_workspace();
  const std::vector<Pose2> poses = bundled_m_poses();
  ASSERT_EQ(poses.size(), 7u);
  double length = 0.0;
  for (size_t i = 0; i < poses.size(); ++i) {
    const Eigen::Vector2d p = poses[i].translation();
    EXPECT_GE(nearest_wall(map, p), 0.6) << "M" << i + 1;
    // Inside: a ray in any direction hits a wall.
    EXPECT_TRUE(std::isfinite(cast_ray(RayWorld::from_walls(map), p, 0.1, 10.0))) << "M" << i + 1;
    if (i > 0) length += (p - poses[i - 1].translation()).norm();
  }
  EXPECT_GT(length, 5.0);
  EXPECT_LT(length, 8.0);
}

TEST(BundledWorkspace, EveryMPoseSeesWallsWithEachPepperLaser) {
  const WallMap map = bundled_workspace();
  for (const Pose2& pose : bundled_m_poses()) {
    const Scan scan = simulate_scan(RayWorld::from_walls(map), pose, pepper_lidar_layout());
    for (const Laser& laser : scan.lasers) {
      size_t returns = 0;
      for (size_t i = 0; i < laser.ranges_m.size(); ++i) returns += laser.is_return(i) ? 1 : 0;
      EXPECT_GE(returns, 8u);
    }
  }
}

TEST(BundledWorkspace, TrapPoseHasANearlyAsGoodTwin) {
  const WallMap map = bundled_workspace();
  const Pose2 p1 = bundled_trap_pose();
  const Pose2 twin = bundled_trap_twin_pose();
  EXPECT_GT((p1.translation() - twin.translation()).norm(), 1.5);
  EXPECT_GE(nearest_wall(map, p1.translation()), 0.5);
  EXPECT_GE(nearest_wall(map, twin.translation()), 0.4);
  const std::vector<Eigen::Vector2f> points = pepper_points(map, p1);
  ASSERT_GE(points.size(), 25u);
  const double at_truth = fitness(map, points, p1);
  const double at_twin = fitness(map, points, twin);
  EXPECT_LT(at_truth, 1e-6);
  // The twin explains P1's scan to within a few cm per point: a local minimum that
  // sensor noise (pcL 5-10 %) can make look better than the truth.
  EXPECT_LT(at_twin, 0.05);
  EXPECT_GT(at_twin, 0.002);  // but not a perfect symmetry
  // An arbitrary nearby pose is clearly worse than the twin.
  EXPECT_GT(fitness(map, points, Pose2(twin.x - 0.3, twin.y, twin.theta)), 2.0 * at_twin);
  EXPECT_GT(fitness(map, points, Pose2(twin.x, twin.y, twin.theta + 0.3)), 1.3 * at_twin);
  // And it is a local minimum: small moves only make it worse.
  for (const Pose2& step : {Pose2(0.02, 0, 0), Pose2(-0.02, 0, 0), Pose2(0, 0.02, 0),
                            Pose2(0, -0.02, 0), Pose2(0, 0, 0.02), Pose2(0, 0, -0.02)}) {
    EXPECT_GT(
        fitness(map, points, Pose2(twin.x + step.x, twin.y + step.y, twin.theta + step.theta)),
        at_twin);
  }
}

}  // namespace
}  // namespace psoloc
