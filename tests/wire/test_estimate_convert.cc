#include "wire/estimate_convert.h"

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

  ASSERT_TRUE(estimate.has_pose());
  EXPECT_EQ(estimate.pose().x(), 1.0);
  EXPECT_EQ(estimate.pose().y(), 2.0);
  EXPECT_EQ(estimate.pose().theta(), 0.5);
  EXPECT_EQ(estimate.fitness(), 0.02);
  EXPECT_EQ(estimate.repeats(), 3U);
  EXPECT_EQ(estimate.evaluations(), 2100U);
  EXPECT_EQ(estimate.compute_ms(), 12.5);
  EXPECT_EQ(estimate.anchor_pose().x(), 0.9);
  EXPECT_EQ(estimate.anchor_pose().theta(), 0.4);
}

TEST(EstimateConvert, CovarianceTravelsRowMajor) {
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
  EXPECT_EQ(estimate.covariance(6), 2e-6);    // row 2, column 0
  EXPECT_EQ(estimate.covariance(8), 1e-4);
}

TEST(EstimateConvert, NoCovarianceIsEmptyOnTheWire) {
  LocalizationResult result;
  result.has_pose = true;
  const v1::PoseEstimate estimate = to_proto(result, 1, 0.0, 0);
  EXPECT_EQ(estimate.covariance_size(), 0);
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
  for (int k = 0; k < 3; ++k) {
    const v1::Hypothesis& wire = estimate.hypotheses(k);
    const PoseHypothesis& h = result.hypotheses[static_cast<size_t>(k)];
    EXPECT_EQ(wire.pose().x(), h.pose.x);
    EXPECT_EQ(wire.pose().y(), h.pose.y);
    EXPECT_EQ(wire.pose().theta(), h.pose.theta);
    ASSERT_EQ(wire.covariance_size(), 9);
    EXPECT_EQ(wire.covariance(0), h.covariance(0, 0));
    EXPECT_EQ(wire.covariance(6), h.covariance(2, 0));  // row-major
    EXPECT_EQ(wire.evidence(), h.evidence);
    EXPECT_EQ(wire.share(), h.share);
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
