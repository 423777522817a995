#include "core/map/segment.h"

#include <gtest/gtest.h>

namespace psoloc {
namespace {

TEST(DistanceToSegment, PerpendicularInsideTheSegment) {
  const Segment s{{0.0, 0.0}, {4.0, 0.0}};
  EXPECT_DOUBLE_EQ(distance_to_segment({1.5, 2.0}, s), 2.0);
  EXPECT_DOUBLE_EQ(distance_to_segment({1.5, -0.5}, s), 0.5);
}

TEST(DistanceToSegment, BeyondAnEndIsTheDistanceToThatEnd) {
  const Segment s{{0.0, 0.0}, {4.0, 0.0}};
  EXPECT_DOUBLE_EQ(distance_to_segment({-3.0, 4.0}, s), 5.0);
  EXPECT_DOUBLE_EQ(distance_to_segment({7.0, -4.0}, s), 5.0);
}

TEST(DistanceToSegment, DiagonalSegmentAndOnSegmentPoint) {
  const Segment s{{0.0, 0.0}, {2.0, 2.0}};
  EXPECT_NEAR(distance_to_segment({2.0, 0.0}, s), std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(distance_to_segment({1.0, 1.0}, s), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(s.length(), std::sqrt(8.0));
}

TEST(DistanceToSegment, ZeroLengthSegmentIsAPoint) {
  const Segment s{{1.0, 1.0}, {1.0, 1.0}};
  EXPECT_DOUBLE_EQ(distance_to_segment({4.0, 5.0}, s), 5.0);
}

}  // namespace
}  // namespace psoloc
