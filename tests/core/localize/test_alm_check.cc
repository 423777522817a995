#include "core/localize/alm_check.h"

#include <gtest/gtest.h>

namespace psoloc {
namespace {

TEST(AlmCheck, AcceptsMotionThatAgreesWithOdometry) {
  AlmConfig config;
  const Pose2 previous(1.0, 1.0, 0.5);
  const Pose2 odometry(0.3, 0.05, 0.2);
  const Pose2 current = previous * odometry * Pose2(0.05, -0.05, 0.05);  // small slip
  const AlmCheckResult r = check_motion(previous, current, odometry, config);
  EXPECT_TRUE(r.passed);
  EXPECT_NEAR(r.translation_error_m, std::hypot(0.05, 0.05), 0.02);
}

TEST(AlmCheck, RejectsWhenEitherMarginFails) {
  AlmConfig config;
  const Pose2 previous(1.0, 1.0, 0.0);
  const Pose2 odometry(0.3, 0.0, 0.0);
  // 20 cm off in translation only.
  EXPECT_FALSE(check_motion(previous, previous * Pose2(0.5, 0.0, 0.0), odometry, config).passed);
  // 20 deg off in rotation only.
  EXPECT_FALSE(
      check_motion(previous, previous * Pose2(0.3, 0.0, deg_to_rad(20)), odometry, config).passed);
}

TEST(AlmCheck, Se2CatchesADirectionErrorTheMagnitudeFormMisses) {
  // A trap that moved the right distance but sideways: the paper's magnitude-only
  // check cannot see it, the SE(2) check can.
  AlmConfig se2;
  AlmConfig magnitude;
  magnitude.check = AlmCheck::kMagnitude;
  const Pose2 previous(2.0, 1.0, 0.0);
  const Pose2 odometry(0.4, 0.0, 0.0);
  const Pose2 sideways = previous * Pose2(0.0, 0.4, 0.0);
  EXPECT_FALSE(check_motion(previous, sideways, odometry, se2).passed);
  EXPECT_TRUE(check_motion(previous, sideways, odometry, magnitude).passed);
}

TEST(AlmCheck, MarginsAreConfigurable) {
  AlmConfig config;
  config.max_translation_error_m = 0.05;
  const Pose2 previous;
  EXPECT_FALSE(check_motion(previous, Pose2(0.38, 0, 0), Pose2(0.3, 0, 0), config).passed);
  config.max_translation_error_m = 0.10;
  EXPECT_TRUE(check_motion(previous, Pose2(0.38, 0, 0), Pose2(0.3, 0, 0), config).passed);
}

}  // namespace
}  // namespace psoloc
