// PoseHint: the checked region of an operator's pose hint.

#include "core/localize/pose_hint.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "core/map/map.h"
#include "tests/support/building_maps.h"

namespace psoloc {
namespace {

PoseCovariance diagonal(double sigma_m, double sigma_rad) {
  PoseCovariance c = PoseCovariance::Zero();
  c(0, 0) = c(1, 1) = sigma_m * sigma_m;
  c(2, 2) = sigma_rad * sigma_rad;
  return c;
}

TEST(PoseHint, GatesByMahalanobisDistanceWithTheHeadingWrapped) {
  const auto space = make_search_space(Map(testing::multi_room_building()));
  Result<PoseHint> hint = PoseHint::create(Pose2(5.0, 5.0, 3.1), diagonal(0.5, 0.2), *space);
  ASSERT_TRUE(hint.ok()) << hint.error();
  EXPECT_NEAR(hint->mahalanobis2(Pose2(6.0, 5.0, 3.1)), 4.0, 1e-9);  // 2 sigma in x
  // Across +-pi: 0.1 rad apart, not 2 pi - 0.1.
  const double across = 2.0 * M_PI - 3.13 - 3.1;
  EXPECT_NEAR(hint->mahalanobis2(Pose2(5.0, 5.0, -3.13)), std::pow(across / 0.2, 2), 1e-9);
  EXPECT_TRUE(hint->contains(Pose2(5.5, 5.5, 3.0)));
  EXPECT_FALSE(hint->contains(Pose2(7.0, 5.0, 3.1)));  // 4 sigma
  hint->move(Pose2(1.0, 0.0, 0.0));                    // facing -x: one metre forward is x - 1
  EXPECT_NEAR(hint->pose().x, 5.0 + std::cos(3.1), 1e-12);
}

TEST(PoseHint, SamplesFollowTheCovariance) {
  const auto space = make_search_space(Map(testing::multi_room_building()));
  PoseCovariance c = diagonal(0.4, 0.1);
  c(0, 1) = c(1, 0) = 0.08;  // correlated x and y
  Result<PoseHint> hint = PoseHint::create(Pose2(5.0, 5.0, 0.0), c, *space);
  ASSERT_TRUE(hint.ok()) << hint.error();
  Rng rng(7);
  const int n = 20000;
  double sxx = 0, sxy = 0, stt = 0;
  for (int i = 0; i < n; ++i) {
    const Pose2 p = hint->sample(rng);
    sxx += (p.x - 5.0) * (p.x - 5.0);
    sxy += (p.x - 5.0) * (p.y - 5.0);
    stt += p.theta * p.theta;
  }
  EXPECT_NEAR(sxx / n, 0.16, 0.01);
  EXPECT_NEAR(sxy / n, 0.08, 0.01);
  EXPECT_NEAR(stt / n, 0.01, 0.001);
  EXPECT_NEAR(hint->area_m2(), M_PI * 9.21034 * std::sqrt(0.16 * 0.16 - 0.08 * 0.08), 1e-3);
}

TEST(PoseHint, RefusesWhatCannotBeAHintNamingTheField) {
  const auto space = make_search_space(Map(testing::multi_room_building()));
  PoseCovariance nan = diagonal(0.5, 0.2);
  nan(2, 2) = std::nan("");
  EXPECT_THAT(PoseHint::create(Pose2(5, 5, 0), nan, *space).error(),
              ::testing::HasSubstr("pose_hint.covariance is not finite"));
  EXPECT_THAT(PoseHint::create(Pose2(5, 5, 0), diagonal(0.5, 0.0), *space).error(),
              ::testing::HasSubstr("not positive definite"));
  PoseCovariance indefinite = diagonal(0.5, 0.2);
  indefinite(0, 1) = indefinite(1, 0) = 1.0;
  EXPECT_THAT(PoseHint::create(Pose2(5, 5, 0), indefinite, *space).error(),
              ::testing::HasSubstr("not positive definite"));
  EXPECT_THAT(PoseHint::create(Pose2(std::nan(""), 5, 0), diagonal(0.5, 0.2), *space).error(),
              ::testing::HasSubstr("pose_hint.pose is not finite"));
  EXPECT_THAT(PoseHint::create(Pose2(50, 5, 0), diagonal(0.5, 0.2), *space).error(),
              ::testing::HasSubstr("outside the map's free space"));
}

}  // namespace
}  // namespace psoloc
