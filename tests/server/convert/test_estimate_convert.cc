#include "server/convert/estimate_convert.h"

#include <gtest/gtest.h>

namespace psoloc {
namespace {

TEST(EstimateConvert, CarriesEveryFieldAndTheAnchor) {
  LocalizationResult result;
  result.status = LocalizationStatus::kLocalized;
  result.has_pose = true;
  result.pose = Pose2(1.0, 2.0, 0.5);
  result.fitness = 0.02;
  result.repeats = 3;
  result.evaluations = 2100;
  result.compute_ms = 12.5;
  result.anchor = AnchorEstimate{4.0, Pose2(0.9, 2.0, 0.4)};
  const v1::PoseEstimate estimate = to_proto(result, 42, 5.0, 2);
  EXPECT_EQ(estimate.sequence(), 42U);
  EXPECT_EQ(estimate.timestamp(), 5.0);
  EXPECT_EQ(estimate.status(), v1::STATUS_LOCALIZED);
  EXPECT_EQ(estimate.dropped(), 2U);
  EXPECT_TRUE(estimate.has_anchor());
  EXPECT_EQ(estimate.anchor_timestamp(), 4.0);

  const LocalizationResult back = from_proto(estimate);
  EXPECT_EQ(back.status, result.status);
  EXPECT_EQ(back.pose, result.pose);
  EXPECT_EQ(back.fitness, result.fitness);
  EXPECT_EQ(back.repeats, result.repeats);
  EXPECT_EQ(back.evaluations, result.evaluations);
  EXPECT_EQ(back.compute_ms, result.compute_ms);
  ASSERT_TRUE(back.anchor.has_value());
  EXPECT_EQ(back.anchor->pose, result.anchor->pose);
}

TEST(EstimateConvert, StatusesMapBothWays) {
  for (LocalizationStatus s : {LocalizationStatus::kNeedMoreData, LocalizationStatus::kLocalized,
                               LocalizationStatus::kUnverified, LocalizationStatus::kLost}) {
    EXPECT_EQ(from_proto(to_proto(s)), s);
  }
  LocalizationResult none;
  EXPECT_FALSE(to_proto(none, 1, 0.0, 0).has_pose());
}

}  // namespace
}  // namespace psoloc
