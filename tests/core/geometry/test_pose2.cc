#include "core/geometry/pose2.h"

#include <gtest/gtest.h>

#include "core/common/random.h"
#include "tests/support/pose_matchers.h"

namespace psoloc {
namespace {

using testing::PoseNear;

TEST(Angle, NormalizeWrapsIntoHalfOpenInterval) {
  EXPECT_NEAR(normalize_angle(3 * kPi), kPi, 1e-12);
  EXPECT_NEAR(normalize_angle(-kPi), kPi, 1e-12);
  EXPECT_NEAR(normalize_angle(2 * kPi + 0.1), 0.1, 1e-12);
  EXPECT_NEAR(angle_diff(kPi - 0.1, -kPi + 0.1), -0.2, 1e-12);
}

TEST(Pose2, ComposeMatchesHandComputedCase) {
  const Pose2 a(1.0, 2.0, kPi / 2);
  const Pose2 b(0.5, 0.0, kPi / 2);
  // b's x axis is a's y axis: 0.5 m forward of a is (1, 2.5).
  EXPECT_THAT(a * b, PoseNear(Pose2(1.0, 2.5, kPi), 1e-12, 1e-12));
  EXPECT_TRUE((a * Eigen::Vector2d(1.0, 0.0)).isApprox(Eigen::Vector2d(1.0, 3.0)));
}

TEST(Pose2, InverseAndBetweenAreConsistentOnRandomPoses) {
  Rng rng(7);
  for (int i = 0; i < 200; ++i) {
    const Pose2 a(rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-kPi, kPi));
    const Pose2 b(rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-kPi, kPi));
    EXPECT_THAT(a * a.inverse(), PoseNear(Pose2(), 1e-9, 1e-9));
    EXPECT_THAT(a * Pose2::between(a, b), PoseNear(b, 1e-9, 1e-9));
    const Eigen::Vector2d p(rng.uniform(-1, 1), rng.uniform(-1, 1));
    EXPECT_TRUE(((a * b) * p).isApprox(a * (b * p), 1e-9));
  }
}

TEST(Rng, SameSeedSameStreamDifferentSeedDifferentStream) {
  Rng a(42), b(42), c(43);
  bool differs = false;
  for (int i = 0; i < 100; ++i) {
    const double x = a.uniform();
    EXPECT_EQ(x, b.uniform());
    EXPECT_GE(x, 0.0);
    EXPECT_LT(x, 1.0);
    differs |= x != c.uniform();
  }
  EXPECT_TRUE(differs);
}

TEST(Rng, NormalHasUnitMomentsAndIndexIsInRange) {
  Rng rng(1);
  double sum = 0, sum2 = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double x = rng.normal();
    sum += x;
    sum2 += x * x;
    EXPECT_LT(rng.uniform_index(7), 7u);
  }
  EXPECT_NEAR(sum / n, 0.0, 0.03);
  EXPECT_NEAR(sum2 / n, 1.0, 0.05);
}

}  // namespace
}  // namespace psoloc
