#include "core/sim/odometry_noise.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/sim/bundled_workspace.h"
#include "tests/support/pose_matchers.h"

namespace psoloc {
namespace {

using ::psoloc::testing::PoseNear;

TEST(OdometryNoise, OffIsExact) {
  Rng rng(1);
  const Pose2 delta(0.5, 0.1, 0.3);
  EXPECT_EQ(noisy_odometry_delta(delta, OdometryNoiseParams{}, rng), delta);
}

TEST(OdometryNoise, DriftIsSystematicAndDrawsNothing) {
  OdometryNoiseParams params;
  params.drift = true;
  Rng a(1);
  Rng b(2);
  const Pose2 straight(1.0, 0.0, 0.0);
  const Pose2 da = noisy_odometry_delta(straight, params, a);
  EXPECT_EQ(da, noisy_odometry_delta(straight, params, b));  // independent of the seed
  // 1 m straight: longer by the scale error and turned by the heading bias.
  EXPECT_NEAR(da.translation_norm(), 1.0 + params.drift_translation_scale, 1e-12);
  EXPECT_NEAR(da.theta, params.drift_rotation_rad_per_m, 1e-12);
  // A pure turn is scaled by the rotation scale error.
  const Pose2 turn = noisy_odometry_delta(Pose2(0, 0, 1.0), params, a);
  EXPECT_NEAR(turn.theta, 1.0 + params.drift_rotation_scale, 1e-12);
  EXPECT_NEAR(turn.translation_norm(), 0.0, 1e-12);
}

TEST(OdometryNoise, SlipIsZeroMeanAndProportional) {
  OdometryNoiseParams params;
  params.slip = true;
  Rng rng(11);
  const Pose2 delta(1.0, 0.0, 0.5);
  double sum_t = 0.0;
  double sum_t2 = 0.0;
  double sum_w = 0.0;
  constexpr int kN = 20000;
  for (int i = 0; i < kN; ++i) {
    const Pose2 d = noisy_odometry_delta(delta, params, rng);
    const double et = d.translation_norm() - 1.0;
    sum_t += et;
    sum_t2 += et * et;
    sum_w += angle_diff(d.theta, 0.5);
  }
  EXPECT_NEAR(sum_t / kN, 0.0, 0.002);
  EXPECT_NEAR(std::sqrt(sum_t2 / kN), params.slip_translation_per_m, 0.002);
  EXPECT_NEAR(sum_w / kN, 0.0, 0.002);
  // No motion: no slip.
  EXPECT_THAT(noisy_odometry_delta(Pose2(), params, rng), PoseNear(Pose2(), 1e-12, 1e-12));
}

// Dead reckoning along M1..M7 with slip and drift, averaged over seeds: errors of
// several cm and degrees that grow along the path (paper Table 4: up to 17 cm and
// 18 deg at M7).
TEST(OdometryNoise, DeadReckoningDegradesAlongThePath) {
  OdometryNoiseParams params;
  params.slip = true;
  params.drift = true;
  const std::vector<Pose2> path = bundled_m_poses();
  constexpr int kRuns = 200;
  std::vector<double> pos_err(path.size(), 0.0);
  std::vector<double> rot_err(path.size(), 0.0);
  for (int run = 0; run < kRuns; ++run) {
    Rng rng(1000 + run);
    Pose2 odom = path[0];
    for (size_t i = 1; i < path.size(); ++i) {
      odom = odom * noisy_odometry_delta(Pose2::between(path[i - 1], path[i]), params, rng);
      pos_err[i] += (odom.translation() - path[i].translation()).norm() / kRuns;
      rot_err[i] += std::abs(angle_diff(odom.theta, path[i].theta)) / kRuns;
    }
  }
  EXPECT_GT(pos_err[6], pos_err[1]);
  EXPECT_GT(rot_err[6], rot_err[1]);
  EXPECT_GT(pos_err[6], 0.05);
  EXPECT_LT(pos_err[6], 0.40);
  EXPECT_GT(rad_to_deg(rot_err[6]), 5.0);
  EXPECT_LT(rad_to_deg(rot_err[6]), 30.0);
  EXPECT_GT(pos_err[1], 0.01);
}

}  // namespace
}  // namespace psoloc
