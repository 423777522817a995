#include "core/eval/localization_metrics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace psoloc {
namespace {

TEST(LocalizationMetrics, QeMatchesTheTable2HandCase) {
  // Table 2, NP 70 / Ni 20: |dx| 2 cm, |dy| 4 cm, |dw| 0 deg, repeated 2.05 -> Q_eP1 2.01.
  const std::vector<PoseError> errors = {{0.02, 0.04, 0.0}};
  const std::vector<int> repeats = {2};
  const ErrorSummary s = summarize_errors(errors, repeats);
  EXPECT_NEAR(s.quality_qe, (2.0 + 4.0 + 0.0 + 2.0) / 4.0, 1e-9);
}

TEST(LocalizationMetrics, TrapsAndMeansOverPoses) {
  const std::vector<PoseError> errors = {{0.01, 0.0, 0.0}, {0.2, 0.0, 0.0}, {0.0, 0.0, 0.3}};
  const std::vector<int> repeats = {0, 1, 2};
  const ErrorSummary s = summarize_errors(errors, repeats);
  EXPECT_EQ(s.count, 3);
  EXPECT_EQ(s.traps, 2);
  EXPECT_NEAR(s.mean_dx_cm, 7.0, 1e-9);
  EXPECT_NEAR(s.mean_repeats, 1.0, 1e-9);
  EXPECT_NEAR(s.max_translation_cm, 20.0, 1e-9);
}

TEST(LocalizationMetrics, PoseErrorWrapsHeading) {
  const PoseError e = pose_error(Pose2(0, 0, kPi - 0.01), Pose2(0, 0, -kPi + 0.01));
  EXPECT_NEAR(e.dtheta_rad, 0.02, 1e-9);
}

TEST(LocalizationMetrics, InsideATolerancesEdgeIsRightAndBeyondItWrong) {
  for (const PoseTolerance& t : {kSimulationTolerance, kReferenceTolerance}) {
    const Pose2 truth(1.0, 2.0, kPi - 0.05);  // the heading limit wraps across +-pi
    EXPECT_TRUE(within_tolerance(Pose2(1.0 + 0.99 * t.translation_m, 2.0, truth.theta), truth, t));
    EXPECT_FALSE(within_tolerance(Pose2(1.0 + 1.01 * t.translation_m, 2.0, truth.theta), truth, t));
    EXPECT_TRUE(within_tolerance(Pose2(1.0, 2.0, truth.theta + 0.99 * t.rotation_rad), truth, t));
    EXPECT_FALSE(within_tolerance(Pose2(1.0, 2.0, truth.theta + 1.01 * t.rotation_rad), truth, t));
    EXPECT_FALSE(within_tolerance(Pose2(1.0, 2.0, std::nan("")), truth, t));
  }
  // The paper's trap is leaving the simulation tolerance.
  EXPECT_TRUE(is_trapped(pose_error(Pose2(0.16, 0, 0), Pose2())));
  EXPECT_FALSE(is_trapped(pose_error(Pose2(0.14, 0, 0), Pose2())));
}

}  // namespace
}  // namespace psoloc
