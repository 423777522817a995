#include "core/sim/perturbation.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/sim/bundled_workspace.h"

namespace psoloc {
namespace {

// Mean and standard deviation of u, where the perturbed value is v (1 + pc u / 100).
struct Stats {
  double mean = 0.0;
  double stddev = 0.0;
  double min = 1e9;
  double max = -1e9;
};

Stats stats(const std::vector<double>& u) {
  Stats s;
  for (const double x : u) {
    s.mean += x;
    s.min = std::min(s.min, x);
    s.max = std::max(s.max, x);
  }
  s.mean /= static_cast<double>(u.size());
  for (const double x : u) s.stddev += (x - s.mean) * (x - s.mean);
  s.stddev = std::sqrt(s.stddev / static_cast<double>(u.size()));
  return s;
}

TEST(Perturbation, CornersFollowEq4Statistics) {
  // Eq. (4): each component moves by v * pcc * U[-1, 1] / 100, so
  // u = (v_pc / v - 1) * 100 / pcc is uniform on [-1, 1]: mean 0, sd 1/sqrt(3).
  constexpr double kPcc = 10.0;
  WallMap map;
  Polygon many;
  for (int i = 0; i < 5000; ++i) many.push_back({1.0 + 0.001 * i, 2.0 + 0.002 * i});
  map.polygons.push_back(many);
  Rng rng(42);
  const WallMap out = perturb_corners(map, kPcc, rng);
  ASSERT_EQ(out.polygons.size(), 1u);
  ASSERT_EQ(out.polygons[0].size(), many.size());
  std::vector<double> ux;
  std::vector<double> uy;
  for (size_t i = 0; i < many.size(); ++i) {
    ux.push_back((out.polygons[0][i].x() / many[i].x() - 1.0) * 100.0 / kPcc);
    uy.push_back((out.polygons[0][i].y() / many[i].y() - 1.0) * 100.0 / kPcc);
  }
  for (const Stats& s : {stats(ux), stats(uy)}) {
    EXPECT_NEAR(s.mean, 0.0, 0.03);
    EXPECT_NEAR(s.stddev, 1.0 / std::sqrt(3.0), 0.02);
    EXPECT_GE(s.min, -1.0);
    EXPECT_LE(s.max, 1.0);
    EXPECT_LT(s.min, -0.99);  // the whole interval is used
    EXPECT_GT(s.max, 0.99);
  }
}

TEST(Perturbation, CornerErrorIsProportionalToTheCoordinate) {
  WallMap map = bundled_workspace();
  map.segments.push_back({{1.0, 1.0}, {2.0, 1.0}});
  Rng rng(7);
  const WallMap out = perturb_corners(map, 5.0, rng);
  const Polygon& a = map.polygons[0];
  const Polygon& b = out.polygons[0];
  EXPECT_EQ(b[0], a[0]);  // the origin corner (0, 0) cannot move under Eq. (4)
  bool moved = false;
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_LE(std::abs(b[i].x() - a[i].x()), 0.05 * std::abs(a[i].x()) + 1e-12);
    EXPECT_LE(std::abs(b[i].y() - a[i].y()), 0.05 * std::abs(a[i].y()) + 1e-12);
    moved = moved || (b[i] - a[i]).norm() > 1e-6;
  }
  EXPECT_TRUE(moved);
  ASSERT_EQ(out.segments.size(), 1u);
  EXPECT_NE(out.segments[0].a, map.segments[0].a);
  EXPECT_NEAR(out.segments[0].b.y(), 1.0, 0.05);
}

TEST(Perturbation, ZeroPercentIsIdentityAndSeedIsDeterministic) {
  const WallMap map = bundled_workspace();
  Rng rng0(1);
  EXPECT_EQ(perturb_corners(map, 0.0, rng0).polygons, map.polygons);
  Rng a(99);
  Rng b(99);
  Rng c(100);
  const WallMap pa = perturb_corners(map, 10.0, a);
  EXPECT_EQ(pa.polygons, perturb_corners(map, 10.0, b).polygons);
  EXPECT_NE(pa.polygons, perturb_corners(map, 10.0, c).polygons);
}

Scan constant_scan(double range, size_t beams) {
  Laser laser;
  laser.angle_min_rad = -1.0;
  laser.angle_increment_rad = 2.0 / static_cast<double>(beams);
  laser.range_max_m = 10.0;
  laser.ranges_m.assign(beams, static_cast<float>(range));
  laser.ranges_m[0] = 10.0f;  // no return
  Scan scan;
  scan.lasers.push_back(laser);
  return scan;
}

TEST(Perturbation, RangeModeIsUniformWithinPcl) {
  constexpr double kPcl = 5.0;
  Scan scan = constant_scan(2.0, 20000);
  Rng rng(3);
  perturb_scan(scan, kPcl, LidarPerturbation::kRange, rng);
  const Laser& l = scan.lasers[0];
  EXPECT_FLOAT_EQ(l.ranges_m[0], 10.0f);  // a no-return stays no return
  std::vector<double> u;
  for (size_t i = 1; i < l.ranges_m.size(); ++i)
    u.push_back((l.ranges_m[i] / 2.0 - 1.0) * 100.0 / kPcl);
  const Stats s = stats(u);
  EXPECT_NEAR(s.mean, 0.0, 0.02);
  EXPECT_NEAR(s.stddev, 1.0 / std::sqrt(3.0), 0.01);
  EXPECT_GE(s.min, -1.0 - 1e-5);
  EXPECT_LE(s.max, 1.0 + 1e-5);
}

TEST(Perturbation, CartesianEndpointModeFollowsEq5) {
  constexpr double kPcl = 10.0;
  Scan scan = constant_scan(3.0, 20000);
  Rng rng(4);
  perturb_scan(scan, kPcl, LidarPerturbation::kCartesianEndpoint, rng);
  const Laser& l = scan.lasers[0];
  EXPECT_FLOAT_EQ(l.ranges_m[0], 10.0f);
  std::vector<double> u;
  for (size_t i = 1; i < l.ranges_m.size(); ++i)
    u.push_back((l.ranges_m[i] / 3.0 - 1.0) * 100.0 / kPcl);
  const Stats s = stats(u);
  // |(x (1 + a u1), y (1 + a u2))| / r stays within [1 - a, 1 + a], nearly zero-mean.
  EXPECT_NEAR(s.mean, 0.0, 0.02);
  EXPECT_GE(s.min, -1.0 - 1e-5);
  EXPECT_LE(s.max, 1.0 + 1e-5);
  EXPECT_GT(s.stddev, 0.3);
  EXPECT_LT(s.stddev, 1.0 / std::sqrt(3.0) + 0.01);
}

TEST(Perturbation, PushedBeyondRangeMaxBecomesNoReturn) {
  Scan scan = constant_scan(9.99, 2000);
  Rng rng(5);
  perturb_scan(scan, 10.0, LidarPerturbation::kRange, rng);
  size_t no_return = 0;
  for (size_t i = 1; i < scan.lasers[0].ranges_m.size(); ++i) {
    if (!scan.lasers[0].is_return(i)) {
      ++no_return;
      EXPECT_FLOAT_EQ(scan.lasers[0].ranges_m[i], 10.0f);
    }
  }
  EXPECT_GT(no_return, 800u);  // about half are pushed past 10 m
  EXPECT_LT(no_return, 1200u);
}

}  // namespace
}  // namespace psoloc
