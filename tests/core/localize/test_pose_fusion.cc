// Pose fusion (core/localize/pose_fusion.h) on synthetic per-scan estimates with a
// known truth.

#include "core/localize/pose_fusion.h"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <vector>

#include "core/common/random.h"
#include "core/geometry/angle.h"

namespace psoloc {
namespace {

constexpr OdometryNoise kExactOdometry{0.0, 0.0, 0.0, 0.0};

PoseCovariance diagonal(double sx, double sy, double st) {
  return Eigen::Vector3d(sx * sx, sy * sy, st * st).asDiagonal();
}

// A sample of N(0, covariance).
Eigen::Vector3d draw(const PoseCovariance& covariance, Rng& rng) {
  const Eigen::Matrix3d l = covariance.llt().matrixL();
  return l * Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal());
}

Pose2 plus(const Pose2& pose, const Eigen::Vector3d& e) {
  return Pose2(pose.x + e.x(), pose.y + e.y(), normalize_angle(pose.theta + e.z()));
}

TEST(PoseFusion, NEqualMeasurementsAverageAndShrinkTheCovarianceByN) {
  const PoseCovariance r = diagonal(0.04, 0.02, 0.01);
  const std::vector<Pose2> measured = {Pose2(1.00, 2.00, 0.10), Pose2(1.06, 1.98, 0.12),
                                       Pose2(0.97, 2.03, 0.08), Pose2(1.01, 1.99, 0.10)};
  FusedPose fused{measured[0], r, 1};
  for (size_t i = 1; i < measured.size(); ++i) {
    fused = fuse_measurement(predict_fused(fused, Pose2(), kExactOdometry), measured[i], r);
  }
  EXPECT_EQ(fused.measurements, 4);
  EXPECT_NEAR(fused.pose.x, 1.01, 1e-9);
  EXPECT_NEAR(fused.pose.y, 2.00, 1e-9);
  EXPECT_NEAR(fused.pose.theta, 0.10, 1e-9);
  EXPECT_TRUE(fused.covariance.isApprox(r / 4.0, 1e-9)) << fused.covariance;
}

// The office run of the integrity bench (Pepper, +-5 %): the scans before had seen
// the corridor's x well, one scan then matched 15.5 cm off along x at a 5 cm sigma,
// and the next scans saw nothing along it (the search space's variance there).
TEST(PoseFusion, AScanThatDoesNotSeeADirectionLeavesTheEstimateThere) {
  const Pose2 truth(6.75, 4.30, -kPi / 2);
  FusedPose fused{Pose2(6.77, 4.30, -kPi / 2), diagonal(0.015, 0.01, 0.005), 3};
  const PoseCovariance blind_x = diagonal(5.196, 0.008, 0.004);
  const FusedPose after = fuse_measurement(fused, Pose2(6.90, 4.305, -kPi / 2), blind_x);
  EXPECT_NEAR(after.pose.x, fused.pose.x, 1e-3);
  EXPECT_NEAR(std::sqrt(after.covariance(0, 0)), 0.015, 1e-4);
  // The direction it does see is fused: y moves towards it and gets surer.
  EXPECT_GT(after.pose.y, fused.pose.y);
  EXPECT_LT(after.covariance(1, 1), fused.covariance(1, 1));
  EXPECT_LT(std::abs(after.pose.x - truth.x), 0.05);
}

TEST(PoseFusion, HeadingsAreFusedAcrossTheWrap) {
  const PoseCovariance r = diagonal(0.02, 0.02, 0.02);
  const FusedPose prior{Pose2(0.0, 0.0, kPi - 0.01), r, 1};
  const FusedPose fused = fuse_measurement(prior, Pose2(0.0, 0.0, -kPi + 0.01), r);
  EXPECT_NEAR(std::abs(fused.pose.theta), kPi, 1e-9);  // the mean of the two, not 0
  // 0.02 rad apart under a variance of 2 x 0.02^2, not 2 pi - 0.02.
  EXPECT_NEAR(innovation_nees(prior, Pose2(0.0, 0.0, -kPi + 0.01), r), 0.5, 1e-9);
}

TEST(PoseFusion, PredictionMovesByTheOdometryAndGrowsWithItsNoise) {
  const FusedPose fused{Pose2(1.0, 1.0, kPi / 2), diagonal(0.01, 0.01, 0.01), 2};
  const Pose2 delta(0.2, 0.0, 0.1);
  const FusedPose exact = predict_fused(fused, delta, kExactOdometry);
  EXPECT_NEAR(exact.pose.x, 1.0, 1e-12);
  EXPECT_NEAR(exact.pose.y, 1.2, 1e-12);
  EXPECT_NEAR(exact.pose.theta, kPi / 2 + 0.1, 1e-12);
  const FusedPose noisy = predict_fused(fused, delta, OdometryNoise{});
  EXPECT_GT(noisy.covariance.trace(), exact.covariance.trace());
  EXPECT_EQ(noisy.measurements, 2);
}

// Scan matches along a path, each drawn from its own covariance around the truth
// (some blind along one axis, as in a corridor), carried by the odometry: the fused
// estimate is consistent (mean NEES 3 for x, y, theta) and closer to the truth than
// the latest match alone.
TEST(PoseFusion, IsConsistentAndBeatsTheLatestScanOnSyntheticScans) {
  Rng rng(7);
  constexpr int kTrials = 2000;
  constexpr int kScans = 6;
  const Pose2 step(0.15, 0.0, 0.05);
  double nees_sum = 0.0;
  double fused_sq = 0.0;
  double latest_sq = 0.0;
  for (int t = 0; t < kTrials; ++t) {
    Pose2 truth(rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-kPi, kPi));
    FusedPose fused;
    Eigen::Vector3d latest_error;
    for (int k = 0; k < kScans; ++k) {
      if (k > 0) truth = truth * step;
      // Every other scan sees x poorly (a corridor along x).
      const PoseCovariance r = k % 2 == 0 ? diagonal(0.02, 0.03, 0.01) : diagonal(1.0, 0.01, 0.005);
      const Pose2 measured = plus(truth, draw(r, rng));
      latest_error = Eigen::Vector3d(measured.x - truth.x, measured.y - truth.y,
                                     angle_diff(measured.theta, truth.theta));
      fused = k == 0 ? FusedPose{measured, r, 1}
                     : fuse_measurement(predict_fused(fused, step, kExactOdometry), measured, r);
    }
    const Eigen::Vector3d e(fused.pose.x - truth.x, fused.pose.y - truth.y,
                            angle_diff(fused.pose.theta, truth.theta));
    nees_sum += e.dot(fused.covariance.ldlt().solve(e));
    fused_sq += e.head<2>().squaredNorm();
    latest_sq += latest_error.head<2>().squaredNorm();
  }
  const double nees = nees_sum / kTrials;
  EXPECT_GT(nees, 2.7);
  EXPECT_LT(nees, 3.3);
  EXPECT_LT(fused_sq, 0.1 * latest_sq);
}

}  // namespace
}  // namespace psoloc
