#include "core/eval/localization_metrics.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace psoloc
