// blend_reference: referenced scans keep their pose, scans between two referenced
// scans blend the forward and backward odometry extrapolations by the motion done
// and report their disagreement, and scans outside them have an unbounded spread.

#include "tools/lab/real/reference_blend.h"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <vector>

#include "core/geometry/angle.h"

namespace psoloc {
namespace {

// The robot turns on the spot by 10 deg per scan; the odometry reports only 8 deg
// per scan (20 % slip), so between truths 4 scans apart it misses 8 deg.
struct TurnOnTheSpot {
  std::vector<std::optional<Pose2>> direct;
  std::vector<Pose2> odometry;
  std::vector<Pose2> truth;
};

TurnOnTheSpot turn_on_the_spot() {
  TurnOnTheSpot t;
  for (int i = 0; i < 10; ++i) {
    t.truth.emplace_back(1.0, 2.0, normalize_angle(deg_to_rad(10.0 * i)));
    t.odometry.emplace_back(-3.0, 0.5, normalize_angle(0.3 + deg_to_rad(8.0 * i)));
    t.direct.emplace_back(std::nullopt);
  }
  t.direct[2] = t.truth[2];
  t.direct[6] = t.truth[6];
  return t;
}

TEST(ReferenceBlend, ReferencedScansKeepTheirPose) {
  const TurnOnTheSpot t = turn_on_the_spot();
  const Result<BlendedReference> r = blend_reference(t.direct, t.odometry);
  ASSERT_TRUE(r.ok()) << r.error();
  for (size_t i : {2u, 6u}) {
    EXPECT_DOUBLE_EQ(r->pose[i].theta, t.truth[i].theta);
    EXPECT_EQ(r->spread_m[i], 0.0);
    EXPECT_EQ(r->spread_rad[i], 0.0);
  }
}

TEST(ReferenceBlend, BetweenReferencedScansTheSlipIsSharedAndReported) {
  const TurnOnTheSpot t = turn_on_the_spot();
  const Result<BlendedReference> r = blend_reference(t.direct, t.odometry);
  ASSERT_TRUE(r.ok()) << r.error();
  for (size_t i = 3; i < 6; ++i) {
    // Turning on the spot at a constant rate: the blend recovers the truth exactly,
    // where one-sided extrapolation is off by up to 4 deg.
    EXPECT_NEAR(angle_diff(r->pose[i].theta, t.truth[i].theta), 0.0, 1e-9) << "scan " << i;
    EXPECT_NEAR(r->pose[i].x, 1.0, 1e-9);
    EXPECT_NEAR(r->pose[i].y, 2.0, 1e-9);
    // Forward misses 2 deg per scan since scan 2, backward 2 deg per scan to scan 6.
    EXPECT_NEAR(rad_to_deg(r->spread_rad[i]), 8.0, 1e-9) << "scan " << i;
    EXPECT_NEAR(r->spread_m[i], 0.0, 1e-12);
  }
}

TEST(ReferenceBlend, OutsideTheReferencedScansTheSpreadIsUnbounded) {
  const TurnOnTheSpot t = turn_on_the_spot();
  const Result<BlendedReference> r = blend_reference(t.direct, t.odometry);
  ASSERT_TRUE(r.ok()) << r.error();
  for (size_t i : {0u, 1u, 7u, 9u}) {
    EXPECT_TRUE(std::isinf(r->spread_rad[i])) << "scan " << i;
    EXPECT_TRUE(std::isinf(r->spread_m[i])) << "scan " << i;
  }
  // Scan 7 is the odometry step from scan 6: 8 deg on from the truth there.
  EXPECT_NEAR(rad_to_deg(angle_diff(r->pose[7].theta, t.truth[6].theta)), 8.0, 1e-9);
}

TEST(ReferenceBlend, BadInputIsAClearError) {
  const TurnOnTheSpot t = turn_on_the_spot();
  std::vector<Pose2> short_odometry(t.odometry.begin(), t.odometry.end() - 1);
  const Result<BlendedReference> sizes = blend_reference(t.direct, short_odometry);
  ASSERT_FALSE(sizes.ok());
  EXPECT_NE(sizes.error().find("odometry"), std::string::npos) << sizes.error();
  const std::vector<std::optional<Pose2>> none(t.odometry.size());
  const Result<BlendedReference> empty = blend_reference(none, t.odometry);
  ASSERT_FALSE(empty.ok());
  EXPECT_NE(empty.error().find("no scan"), std::string::npos) << empty.error();
}

}  // namespace
}  // namespace psoloc
