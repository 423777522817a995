#include "core/distance/nearest_wall_distance.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/common/random.h"

namespace psoloc {
namespace {

WallMap random_walls(uint64_t seed, int count) {
  Rng rng(seed);
  WallMap map;
  map.polygons.push_back({{0.0, 0.0}, {6.0, 0.0}, {6.0, 4.0}, {0.0, 4.0}});
  for (int i = 0; i < count; ++i) {
    const Eigen::Vector2d a(rng.uniform(0.0, 6.0), rng.uniform(0.0, 4.0));
    Eigen::Vector2d b(a.x() + rng.normal(0.0, 1.0), a.y() + rng.normal(0.0, 1.0));
    map.segments.push_back({a, b});
  }
  return map;
}

double brute_force(const WallMap& map, const Eigen::Vector2d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const Segment& s : map.walls()) best = std::min(best, distance_to_segment(p, s));
  return best;
}

std::vector<Eigen::Vector2d> queries(uint64_t seed, int count) {
  Rng rng(seed);
  std::vector<Eigen::Vector2d> out;
  for (int i = 0; i < count; ++i) out.emplace_back(rng.uniform(-1.5, 7.5), rng.uniform(-1.5, 5.5));
  return out;
}

std::unique_ptr<NearestWallDistance> build(const Map& map, const DistanceConfig& config) {
  auto built = make_nearest_wall_distance(map, config);
  EXPECT_TRUE(built.ok()) << built.error();
  return built.ok() ? std::move(built).value() : nullptr;
}

TEST(NearestWallDistance, ExactSegmentsMatchBruteForce) {
  const WallMap map = random_walls(21, 25);
  DistanceConfig config;
  config.mode = DistanceMode::kExactSegments;
  const auto distance = build(Map(map), config);
  ASSERT_NE(distance, nullptr);
  for (const Eigen::Vector2d& p : queries(22, 20000)) {
    ASSERT_NEAR(distance->distance(p), brute_force(map, p), 1e-9) << p.transpose();
  }
}

TEST(NearestWallDistance, EquidistantPointsWithinHalfTheSpacing) {
  const WallMap map = random_walls(23, 25);
  DistanceConfig config;
  config.mode = DistanceMode::kEquidistantPoints;
  config.point_spacing_m = 0.05;
  const auto distance = build(Map(map), config);
  ASSERT_NE(distance, nullptr);
  double worst = 0.0;
  for (const Eigen::Vector2d& p : queries(24, 20000)) {
    const double exact = brute_force(map, p);
    const double d = distance->distance(p);
    ASSERT_GE(d, exact - 1e-9);  // never nearer than the walls
    ASSERT_LE(d, exact + config.point_spacing_m / 2 + 1e-9) << p.transpose();
    worst = std::max(worst, d - exact);
  }
  std::cout << "equidistant points (0.05 m): worst overestimate " << worst << " m\n";
  EXPECT_GT(worst, 0.0);  // it is an approximation of the walls, not the walls
}

TEST(NearestWallDistance, DistanceFieldWithinResolutionOverSqrt2) {
  const WallMap map = random_walls(25, 25);
  DistanceConfig config;
  config.mode = DistanceMode::kDistanceField;
  config.field_resolution_m = 0.02;
  config.field_margin_m = 0.5;
  const auto distance = build(Map(map), config);
  ASSERT_NE(distance, nullptr);
  // The field covers the walls' bounds plus the margin.
  auto [lo, hi] = map.bounds();
  lo.array() -= config.field_margin_m;
  hi.array() += config.field_margin_m;
  const double bound = config.field_resolution_m / std::sqrt(2.0) + 1e-5;
  double worst = 0.0;
  double sum = 0.0;
  int inside = 0;
  int outside = 0;
  for (const Eigen::Vector2d& p : queries(26, 20000)) {
    const double truth = brute_force(map, p);
    const double d = distance->distance(p);
    if ((p.array() >= lo.array()).all() && (p.array() <= hi.array()).all()) {
      const double err = std::abs(d - truth);
      ASSERT_LE(err, bound) << p.transpose();
      worst = std::max(worst, err);
      sum += err;
      ++inside;
    } else {
      // Outside: clamped lookup + distance to the box, an upper bound (triangle inequality).
      ASSERT_GE(d, truth - bound) << p.transpose();
      ++outside;
    }
  }
  ASSERT_GT(inside, 1000);
  ASSERT_GT(outside, 100);
  std::cout << "distance field (0.02 m): worst error " << worst << " m, mean " << sum / inside
            << " m, bound " << bound << " m\n";
}

TEST(NearestWallDistance, BatchEqualsSingleForEveryMode) {
  const WallMap map = random_walls(27, 10);
  for (DistanceMode mode : {DistanceMode::kEquidistantPoints, DistanceMode::kExactSegments,
                            DistanceMode::kDistanceField}) {
    DistanceConfig config;
    config.mode = mode;
    const auto distance = build(Map(map), config);
    ASSERT_NE(distance, nullptr);
    std::vector<Eigen::Vector2f> points;
    for (const Eigen::Vector2d& p : queries(28, 500)) points.push_back(p.cast<float>());
    std::vector<float> out(points.size(), -1.0f);
    distance->distances(points, out);
    for (size_t i = 0; i < points.size(); ++i) {
      EXPECT_NEAR(out[i], distance->distance(points[i].cast<double>()), 1e-5) << to_string(mode);
    }
  }
}

TEST(NearestWallDistance, ParseAndPrintModes) {
  for (DistanceMode mode : {DistanceMode::kEquidistantPoints, DistanceMode::kExactSegments,
                            DistanceMode::kDistanceField}) {
    auto parsed = parse_distance_mode(to_string(mode));
    ASSERT_TRUE(parsed.ok());
    EXPECT_EQ(*parsed, mode);
  }
  auto bad = parse_distance_mode("fast");
  ASSERT_FALSE(bad.ok());
  EXPECT_THAT(bad.error(), ::testing::HasSubstr("fast"));
}

TEST(NearestWallDistance, FactoryRejectsBadInput) {
  DistanceConfig config;
  auto empty = make_nearest_wall_distance(Map(WallMap{}), config);
  ASSERT_FALSE(empty.ok());
  EXPECT_THAT(empty.error(), ::testing::HasSubstr("no walls"));

  const Map map(random_walls(1, 2));
  config.field_resolution_m = 0.0;
  EXPECT_THAT(make_nearest_wall_distance(map, config).error(),
              ::testing::HasSubstr("field_resolution_m"));
  config = {};
  config.field_margin_m = -1.0;
  EXPECT_THAT(make_nearest_wall_distance(map, config).error(),
              ::testing::HasSubstr("field_margin_m"));
  config = {};
  config.mode = DistanceMode::kEquidistantPoints;
  config.point_spacing_m = std::nan("");
  EXPECT_THAT(make_nearest_wall_distance(map, config).error(),
              ::testing::HasSubstr("point_spacing_m"));
  config.point_spacing_m = 1e-9;  // 2e10 points
  EXPECT_THAT(make_nearest_wall_distance(map, config).error(), ::testing::HasSubstr("cap"));

  OccupancyGrid grid;
  grid.width = 4;
  grid.height = 4;
  grid.cells.assign(16, 0);
  for (DistanceMode mode : {DistanceMode::kEquidistantPoints, DistanceMode::kExactSegments,
                            DistanceMode::kDistanceField}) {
    config = {};
    config.mode = mode;
    auto no_walls = make_nearest_wall_distance(Map(grid), config);
    ASSERT_FALSE(no_walls.ok()) << to_string(mode);
    EXPECT_THAT(no_walls.error(), ::testing::HasSubstr("no occupied cell"));
  }
}

}  // namespace
}  // namespace psoloc
