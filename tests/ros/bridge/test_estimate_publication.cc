#include "ros/bridge/estimate_publication.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace psoloc::bridge {
namespace {

std::string value_of(const EstimatePublication& p, const std::string& key) {
  for (const auto& [k, v] : p.values) {
    if (k == key) return v;
  }
  return "<missing>";
}

TEST(EstimatePublication, CovarianceGoesToTheXYAndYawEntriesOfTheRosMatrix) {
  client::PoseCovariance c = {1, 2, 3, 4, 5, 6, 7, 8, 9};
  const RosCovariance r = to_ros_covariance(c);
  EXPECT_EQ(r[0], 1);   // xx
  EXPECT_EQ(r[1], 2);   // xy
  EXPECT_EQ(r[5], 3);   // x yaw
  EXPECT_EQ(r[6], 4);   // yx
  EXPECT_EQ(r[7], 5);   // yy
  EXPECT_EQ(r[11], 6);  // y yaw
  EXPECT_EQ(r[30], 7);  // yaw x
  EXPECT_EQ(r[31], 8);  // yaw y
  EXPECT_EQ(r[35], 9);  // yaw yaw
  EXPECT_EQ(r[14], 0);  // z z
  double sum = 0;
  for (double v : r) sum += v;
  EXPECT_EQ(sum, 45);  // nothing else set
}

TEST(EstimatePublication, ARejectedScanIsAWarningThatNamesTheField) {
  client::PoseEstimate e;
  e.status = client::LocalizationStatus::kRejected;
  e.rejection = "scan.lasers[0].range_max is 200000, must be > range_min (0) and <= 100000";
  const EstimatePublication p = plan_publication(e, {}, 1.0);
  EXPECT_FALSE(p.publish_pose);
  EXPECT_EQ(p.level, DiagnosticLevel::kWarn);
  EXPECT_EQ(p.message, "REJECTED: " + e.rejection);
}

TEST(EstimatePublication, AnInitialPoseCovarianceComesBackFromTheXYAndYawEntries) {
  // RViz's 2D Pose Estimate: 0.25 m^2 in x and y, 0.0685 rad^2 in yaw.
  RosCovariance r{};
  r[0] = 0.25;
  r[7] = 0.25;
  r[35] = 0.06853891945200942;
  r[14] = r[21] = r[28] = 99.0;  // z, roll, pitch: not psoloc's
  r[1] = r[6] = 0.01;
  const client::PoseCovariance c = from_ros_covariance(r);
  EXPECT_EQ(c, (client::PoseCovariance{0.25, 0.01, 0, 0.01, 0.25, 0, 0, 0, 0.06853891945200942}));
  EXPECT_EQ(from_ros_covariance(to_ros_covariance({1, 2, 3, 4, 5, 6, 7, 8, 9})),
            (client::PoseCovariance{1, 2, 3, 4, 5, 6, 7, 8, 9}));
}

TEST(EstimatePublication, OnlyAVerifiedPoseIsPublished) {
  client::PoseEstimate e;
  e.has_pose = true;
  e.pose = {1.0, 2.0, 0.5};
  for (const client::LocalizationStatus s :
       {client::LocalizationStatus::kNeedMoreData, client::LocalizationStatus::kUnverified,
        client::LocalizationStatus::kLost, client::LocalizationStatus::kAmbiguous,
        client::LocalizationStatus::kRejected, client::LocalizationStatus::kUnspecified}) {
    e.status = s;
    EXPECT_FALSE(plan_publication(e, {}, 0.0).publish_pose) << client::to_string(s);
  }
  e.status = client::LocalizationStatus::kLocalized;
  const EstimatePublication p = plan_publication(e, {}, 12.5);
  EXPECT_TRUE(p.publish_pose);
  EXPECT_EQ(p.level, DiagnosticLevel::kOk);
  EXPECT_EQ(p.message, "LOCALIZED");
  EXPECT_EQ(value_of(p, "latency_ms"), "12.5");
  e.has_pose = false;
  EXPECT_FALSE(plan_publication(e, {}, 0.0).publish_pose);
}

TEST(EstimatePublication, UsesPsolocsCovarianceOrTheDocumentedFallback) {
  client::PoseEstimate e;
  e.status = client::LocalizationStatus::kLocalized;
  e.has_pose = true;
  FallbackCovariance fallback;
  fallback.xy_variance_m2 = 0.04;
  fallback.yaw_variance_rad2 = 0.01;
  EstimatePublication p = plan_publication(e, fallback, 0.0);
  EXPECT_TRUE(p.covariance_is_fallback);
  EXPECT_EQ(p.covariance[0], 0.04);
  EXPECT_EQ(p.covariance[7], 0.04);
  EXPECT_EQ(p.covariance[35], 0.01);
  EXPECT_EQ(value_of(p, "covariance"), "fallback");
  e.covariance = client::PoseCovariance{0.001, 0, 0, 0, 0.002, 0, 0, 0, 0.003};
  p = plan_publication(e, fallback, 0.0);
  EXPECT_FALSE(p.covariance_is_fallback);
  EXPECT_EQ(p.covariance[7], 0.002);
  EXPECT_EQ(value_of(p, "covariance"), "psoloc");
}

TEST(EstimatePublication, TheCloudHoldsTheHypothesesOrElseThePose) {
  client::PoseEstimate e;
  e.status = client::LocalizationStatus::kAmbiguous;
  e.has_pose = true;
  e.pose = {9.0, 9.0, 0.0};
  e.hypotheses.resize(2);
  e.hypotheses[0].pose = {1.0, 0.0, 0.0};
  e.hypotheses[1].pose = {2.0, 0.0, 0.0};
  EstimatePublication p = plan_publication(e, {}, 0.0);
  ASSERT_EQ(p.cloud.size(), 2u);
  EXPECT_EQ(p.cloud[1].x, 2.0);
  EXPECT_EQ(p.level, DiagnosticLevel::kWarn);
  EXPECT_EQ(value_of(p, "hypotheses"), "2");
  e.hypotheses.clear();
  p = plan_publication(e, {}, 0.0);
  ASSERT_EQ(p.cloud.size(), 1u);
  EXPECT_EQ(p.cloud[0].x, 9.0);
  e.has_pose = false;
  EXPECT_TRUE(plan_publication(e, {}, 0.0).cloud.empty());
}

TEST(EstimatePublication, LostIsAnErrorLevel) {
  EXPECT_EQ(diagnostic_level(client::LocalizationStatus::kLost), DiagnosticLevel::kError);
  EXPECT_EQ(diagnostic_level(client::LocalizationStatus::kUnverified), DiagnosticLevel::kWarn);
}

}  // namespace
}  // namespace psoloc::bridge
