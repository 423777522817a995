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

TEST(EstimateConvert, CovarianceTravelsRowMajorAndBack) {
  LocalizationResult result;
  result.status = LocalizationStatus::kLocalized;
  result.has_pose = true;
  PoseCovariance c;
  c << 4e-4, 1e-5, 2e-6, 1e-5, 9e-4, -3e-6, 2e-6, -3e-6, 1e-4;
  c(0, 1) = 1.5e-5;  // asymmetric on purpose: the order of the 9 values is checked
  result.covariance = c;
  const v1::PoseEstimate estimate = to_proto(result, 1, 0.0, 0);
  ASSERT_EQ(estimate.covariance_size(), 9);
  EXPECT_EQ(estimate.covariance(1), 1.5e-5);  // row 0, column 1
  EXPECT_EQ(estimate.covariance(3), 1e-5);    // row 1, column 0
  EXPECT_EQ(estimate.covariance(8), 1e-4);
  const LocalizationResult back = from_proto(estimate);
  ASSERT_TRUE(back.covariance.has_value());
  EXPECT_EQ(*back.covariance, c);
}

TEST(EstimateConvert, NoCovarianceIsEmptyOnTheWire) {
  LocalizationResult result;
  result.has_pose = true;
  const v1::PoseEstimate estimate = to_proto(result, 1, 0.0, 0);
  EXPECT_EQ(estimate.covariance_size(), 0);
  EXPECT_FALSE(from_proto(estimate).covariance.has_value());
}

TEST(EstimateConvert, HypothesesTravelInOrderWithTheirCovariance) {
  LocalizationResult result;
  result.status = LocalizationStatus::kAmbiguous;
  for (int k = 0; k < 3; ++k) {
    PoseHypothesis h;
    h.pose = Pose2(1.0 * k, 2.0 - k, 0.1 * k);
    h.covariance = PoseCovariance::Identity() * (1e-3 * (k + 1));
    h.covariance(2, 0) = 1e-5 * k;
    h.evidence = 5.0 - k;
    h.share = (3.0 - k) / 6.0;
    result.hypotheses.push_back(h);
  }
  const v1::PoseEstimate estimate = to_proto(result, 7, 1.0, 0);
  EXPECT_EQ(estimate.status(), v1::STATUS_AMBIGUOUS);
  ASSERT_EQ(estimate.hypotheses_size(), 3);
  const LocalizationResult back = from_proto(estimate);
  ASSERT_EQ(back.hypotheses.size(), result.hypotheses.size());
  for (size_t k = 0; k < result.hypotheses.size(); ++k) {
    EXPECT_EQ(back.hypotheses[k].pose, result.hypotheses[k].pose);
    EXPECT_EQ(back.hypotheses[k].covariance, result.hypotheses[k].covariance);
    EXPECT_EQ(back.hypotheses[k].evidence, result.hypotheses[k].evidence);
    EXPECT_EQ(back.hypotheses[k].share, result.hypotheses[k].share);
  }
}

TEST(EstimateConvert, StatusesMapBothWays) {
  for (LocalizationStatus s : {LocalizationStatus::kNeedMoreData, LocalizationStatus::kLocalized,
                               LocalizationStatus::kUnverified, LocalizationStatus::kLost,
                               LocalizationStatus::kAmbiguous}) {
    EXPECT_EQ(from_proto(to_proto(s)), s);
  }
  LocalizationResult none;
  EXPECT_FALSE(to_proto(none, 1, 0.0, 0).has_pose());
}

}  // namespace
}  // namespace psoloc
