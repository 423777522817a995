// The SDK's SE(2) helpers, against hand-computed values and the core's Pose2.
#include "psoloc/client/se2.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/geometry/pose2.h"

namespace psoloc::client {
namespace {

void expect_pose(const Pose2& actual, double x, double y, double theta) {
  EXPECT_NEAR(actual.x, x, 1e-12);
  EXPECT_NEAR(actual.y, y, 1e-12);
  EXPECT_NEAR(actual.theta, theta, 1e-12);
}

TEST(Se2, ComposeAppliesSecondInFirstsFrame) {
  // Drive 1 m, turn left 90 deg, drive 1 m: end at (1, 1) facing +y.
  expect_pose(compose(Pose2{1.0, 0.0, M_PI / 2}, Pose2{1.0, 0.0, 0.0}), 1.0, 1.0, M_PI / 2);
}

TEST(Se2, InverseUndoesCompose) {
  const Pose2 a{0.3, -1.2, 2.5};
  expect_pose(compose(a, inverse(a)), 0.0, 0.0, 0.0);
  expect_pose(compose(inverse(a), a), 0.0, 0.0, 0.0);
}

TEST(Se2, BetweenGivesTheDeltaThatComposesBack) {
  const Pose2 from{1.0, 2.0, 3.0};
  const Pose2 to{-0.5, 0.7, -2.9};
  const Pose2 d = between(from, to);
  const Pose2 back = compose(from, d);
  expect_pose(back, to.x, to.y, to.theta);
}

TEST(Se2, AgreesWithCorePose2) {
  const psoloc::Pose2 a(0.4, -0.2, 1.1);
  const psoloc::Pose2 b(-1.3, 0.8, -2.7);
  const psoloc::Pose2 core = a * b;
  expect_pose(compose(Pose2{a.x, a.y, a.theta}, Pose2{b.x, b.y, b.theta}), core.x, core.y,
              core.theta);
}

TEST(Se2, OdometryCompositionIsAssociative) {
  // Coalescing folds deltas pairwise in arrival order; grouping must not matter.
  const OdometryDelta d1{0.10, 0.01, 0.20};
  const OdometryDelta d2{0.05, -0.02, -0.40};
  const OdometryDelta d3{0.20, 0.00, 1.30};
  const OdometryDelta left = compose(compose(d1, d2), d3);
  const OdometryDelta right = compose(d1, compose(d2, d3));
  EXPECT_NEAR(left.dx_m, right.dx_m, 1e-12);
  EXPECT_NEAR(left.dy_m, right.dy_m, 1e-12);
  EXPECT_NEAR(left.dtheta_rad, right.dtheta_rad, 1e-12);
}

TEST(Se2, NormalizeAngleWrapsIntoHalfOpenInterval) {
  EXPECT_NEAR(normalize_angle(3 * M_PI / 2), -M_PI / 2, 1e-12);
  EXPECT_NEAR(normalize_angle(-M_PI), M_PI, 1e-12);
  EXPECT_NEAR(normalize_angle(M_PI), M_PI, 1e-12);
  EXPECT_NEAR(normalize_angle(7.0), 7.0 - 2 * M_PI, 1e-12);
  // Many quarter turns compose to the right heading, kept in (-pi, pi].
  Pose2 p;
  for (int i = 0; i < 6; ++i) p = compose(p, Pose2{0.0, 0.0, M_PI / 2});
  EXPECT_NEAR(p.theta, M_PI, 1e-9);
}

}  // namespace
}  // namespace psoloc::client
