#include "core/distance/segment_index.h"

#include <gtest/gtest.h>

#include <limits>

#include "core/common/random.h"

namespace psoloc {
namespace {

double brute_force(const std::vector<Segment>& segments, const Eigen::Vector2d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const Segment& s : segments) best = std::min(best, distance_to_segment(p, s));
  return best;
}

TEST(SegmentIndex, ExactInsideAndOutsideTheCoveredBox) {
  Rng rng(4);
  std::vector<Segment> segments;
  for (int i = 0; i < 80; ++i) {
    const Eigen::Vector2d a(rng.uniform(0.0, 10.0), rng.uniform(0.0, 6.0));
    const Eigen::Vector2d d(rng.normal(0.0, 1.5), rng.normal(0.0, 1.5));
    segments.push_back({a, a + d});
  }
  segments.push_back({{3.0, 3.0}, {3.0, 3.0}});  // a point
  const SegmentIndex index(segments, {-1.0, -1.0}, {11.0, 7.0});
  EXPECT_EQ(index.segment_count(), segments.size());
  for (int i = 0; i < 20000; ++i) {
    // Mostly inside the covered box, some far outside (ring-search path).
    const double spread = i % 10 == 0 ? 40.0 : 7.0;
    const Eigen::Vector2d p(5.0 + rng.uniform(-spread, spread), 3.0 + rng.uniform(-spread, spread));
    ASSERT_NEAR(index.distance(p), brute_force(segments, p), 1e-9) << p.transpose();
  }
}

TEST(SegmentIndex, SingleLongDiagonalWall) {
  const std::vector<Segment> segments = {{{0.0, 0.0}, {100.0, 50.0}}};
  const SegmentIndex index(segments, {0.0, 0.0}, {100.0, 50.0});
  Rng rng(5);
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector2d p(rng.uniform(-10.0, 110.0), rng.uniform(-10.0, 60.0));
    ASSERT_NEAR(index.distance(p), brute_force(segments, p), 1e-9);
  }
}

}  // namespace
}  // namespace psoloc
