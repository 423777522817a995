#include "tools/lab/integrity/integrity_score.h"

#include <gtest/gtest.h>

#include <cmath>

namespace psoloc {
namespace {

JudgedScan scan(LocalizationStatus status, const Pose2& pose, const Pose2& truth) {
  JudgedScan s;
  s.result.status = status;
  s.result.has_pose = status != LocalizationStatus::kNeedMoreData;
  s.result.pose = pose;
  s.result.covariance = PoseCovariance(Eigen::Vector3d(0.01, 0.04, 0.0025).asDiagonal());
  s.truth = truth;
  return s;
}

TEST(Nees, IsTheMahalanobisDistanceSquaredWithTheHeadingWrapped) {
  const PoseCovariance c = Eigen::Vector3d(0.01, 0.04, 0.0025).asDiagonal();
  // 0.1 m in x (1 sigma), 0.4 m in y (2 sigma), 0.05 rad across +-pi (1 sigma).
  EXPECT_NEAR(nees(Pose2(1.1, 0.4, 3.12), c, Pose2(1.0, 0.0, -3.1131853071795863)), 1 + 4 + 1,
              1e-6);
  EXPECT_TRUE(std::isnan(nees(Pose2(), PoseCovariance::Zero(), Pose2())));
}

TEST(ScoreRun, CountsVerifiedWrongCoverageAndTheFirstFix) {
  const Pose2 truth(1.0, 1.0, 0.0);
  std::vector<JudgedScan> scans = {
      scan(LocalizationStatus::kNeedMoreData, Pose2(), truth),
      scan(LocalizationStatus::kAmbiguous, Pose2(4.0, 1.0, kPi), truth),
      scan(LocalizationStatus::kLocalized, Pose2(1.05, 1.0, 0.0), truth),  // right
      scan(LocalizationStatus::kLocalized, Pose2(1.2, 1.0, 0.0), truth),   // 20 cm: wrong
      scan(LocalizationStatus::kLocalized, Pose2(1.0, 1.0, 0.3), truth),   // 17 deg: wrong
      scan(LocalizationStatus::kUnverified, Pose2(1.0, 1.0, 0.0), truth),
  };
  scans[5].judged = false;  // e.g. no trusted reference there
  const RunScore s = score_run(scans, 2, kSimulationTolerance);
  EXPECT_EQ(s.scans, 6U);
  EXPECT_EQ(s.judged, 5U);
  EXPECT_EQ(s.verified, 3U);
  EXPECT_EQ(s.wrong, 2U);
  EXPECT_EQ(s.ambiguous, 1U);
  ASSERT_TRUE(s.scans_to_fix.has_value());
  EXPECT_EQ(*s.scans_to_fix, 3U);
  EXPECT_EQ(s.after_unique, 3U);  // scans 2..4; scan 5 is not judged
  EXPECT_EQ(s.verified_after_unique, 3U);
  EXPECT_EQ(s.after_fix, 3U);  // scans 2..4 again: the fix is scan 2, scan 5 is not judged
  EXPECT_EQ(s.verified_after_fix, 3U);
  EXPECT_NEAR(s.error_sum_m, 0.05, 1e-9);  // the one right verified pose
  EXPECT_EQ(s.nees_count, 1U);
  EXPECT_NEAR(s.nees_sum, 0.05 * 0.05 / 0.01, 1e-9);
  EXPECT_EQ(s.nees_count_all, 3U);

  RunScore total;
  accumulate(total, s);
  accumulate(total, s);
  EXPECT_EQ(total.wrong, 4U);
  EXPECT_EQ(total.scans, 12U);
}

TEST(ScoreRun, AnUnverifiedScanIsScoredByItsEstimateAtTheTruth) {
  const Pose2 truth(1.0, 1.0, 0.0);
  const PoseCovariance c = Eigen::Vector3d(0.01, 0.04, 0.0025).asDiagonal();
  // AMBIGUOUS between the truth's place (0.1 m off in x: NEES 1) and a half-turn
  // twin: the twin is not the truth, so only the first counts.
  JudgedScan ambiguous = scan(LocalizationStatus::kAmbiguous, Pose2(4.0, 1.0, kPi), truth);
  ambiguous.result.hypotheses = {{Pose2(4.0, 1.0, kPi), c, 0.0, 0.5},
                                 {Pose2(1.1, 1.0, 0.0), c, 0.0, 0.5}};
  // UNVERIFIED with no hypotheses listed: its pose, 0.2 m off in y (NEES 1).
  JudgedScan unverified = scan(LocalizationStatus::kUnverified, Pose2(1.0, 1.2, 0.0), truth);
  const RunScore wide = score_run({ambiguous, unverified}, std::nullopt, {0.25, 0.3});
  EXPECT_EQ(wide.unverified_nees_count, 2U);
  EXPECT_NEAR(wide.unverified_nees_sum, 2.0, 1e-9);
  // At 15 cm the unverified pose is not at the truth: nothing to score on it.
  const RunScore tight = score_run({ambiguous, unverified}, std::nullopt, kSimulationTolerance);
  EXPECT_EQ(tight.unverified_nees_count, 1U);
  EXPECT_NEAR(tight.unverified_nees_sum, 1.0, 1e-9);
  EXPECT_EQ(tight.nees_count_all, 0U);  // nothing was verified
}

TEST(ScoreRun, NoFixAndNoUniqueObservation) {
  const std::vector<JudgedScan> scans = {scan(LocalizationStatus::kAmbiguous, Pose2(), Pose2()),
                                         scan(LocalizationStatus::kAmbiguous, Pose2(), Pose2())};
  const RunScore s = score_run(scans, std::nullopt, kSimulationTolerance);
  EXPECT_FALSE(s.scans_to_fix.has_value());
  EXPECT_EQ(s.after_unique, 0U);
  EXPECT_EQ(s.after_fix, 0U);
  EXPECT_EQ(s.ambiguous, 2U);
}

}  // namespace
}  // namespace psoloc
