#include "core/localize/motion_prior.h"

#include <gtest/gtest.h>

namespace psoloc {
namespace {

TEST(MotionPrior, ZeroAtThePredictionAndWeightAtOneSigma) {
  const MotionPrior prior{Pose2(1.0, 2.0, 3.0), 0.01, 0.05, 0.1};
  EXPECT_DOUBLE_EQ(prior.penalty(Pose2(1.0, 2.0, 3.0)), 0.0);
  EXPECT_NEAR(prior.penalty(Pose2(1.05, 2.0, 3.0)), 0.01, 1e-12);
  EXPECT_NEAR(prior.penalty(Pose2(1.0, 1.95, 3.0)), 0.01, 1e-12);
  EXPECT_NEAR(prior.penalty(Pose2(1.0, 2.0, 3.1)), 0.01, 1e-12);
  // Quadratic: two sigmas in both cost 4 + 4 weights.
  EXPECT_NEAR(prior.penalty(Pose2(1.1, 2.0, 3.2)), 0.08, 1e-12);
}

TEST(MotionPrior, HeadingDifferenceWrapsAroundPi) {
  const MotionPrior prior{Pose2(0.0, 0.0, kPi - 0.05), 0.01, 0.05, 0.1};
  // -pi + 0.05 is 0.1 rad away, not 2 pi - 0.1.
  EXPECT_NEAR(prior.penalty(Pose2(0.0, 0.0, -kPi + 0.05)), 0.01, 1e-9);
}

TEST(MotionPrior, WeightZeroIsOff) {
  const MotionPrior prior{Pose2(), 0.0, 0.05, 0.05};
  EXPECT_EQ(prior.penalty(Pose2(10.0, -3.0, 1.0)), 0.0);
}

}  // namespace
}  // namespace psoloc
