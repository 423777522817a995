#include "core/sim/random_path.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/sim/worlds/worlds.h"

namespace psoloc {
namespace {

constexpr uint64_t kSeeds = 100;

double clearance(const std::vector<Segment>& walls, const Eigen::Vector2d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const Segment& s : walls) best = std::min(best, distance_to_segment(p, s));
  return best;
}

TEST(RandomPath, SameSeedSamePath) {
  for (const World& world : all_worlds()) {
    const Result<std::vector<Pose2>> a = random_waypoints(world, 7);
    const Result<std::vector<Pose2>> b = random_waypoints(world, 7);
    ASSERT_TRUE(a.ok()) << a.error();
    ASSERT_TRUE(b.ok()) << b.error();
    ASSERT_EQ(a->size(), b->size()) << world.name;
    for (size_t i = 0; i < a->size(); ++i) {
      EXPECT_EQ((*a)[i].x, (*b)[i].x) << world.name << " waypoint " << i;
      EXPECT_EQ((*a)[i].y, (*b)[i].y) << world.name << " waypoint " << i;
      EXPECT_EQ((*a)[i].theta, (*b)[i].theta) << world.name << " waypoint " << i;
    }
  }
}

TEST(RandomPath, DifferentSeedsGiveDifferentPaths) {
  for (const World& world : all_worlds()) {
    std::vector<Pose2> starts;
    for (uint64_t seed = 1; seed <= 20; ++seed) {
      const Result<std::vector<Pose2>> path = random_waypoints(world, seed);
      ASSERT_TRUE(path.ok()) << path.error();
      for (const Pose2& other : starts) {
        EXPECT_GT((path->front().translation() - other.translation()).norm(), 1e-6)
            << world.name << " seed " << seed;
      }
      starts.push_back(path->front());
    }
  }
}

// Every world, many seeds: the world with the random path passes validate(), the
// path is straight legs joined by turns on the spot, and is about as long as the
// hand path (short by less than one leg, or ended at a dead end).
TEST(RandomPath, ValidatesForManySeedsInEveryWorld) {
  const RandomPathOptions options;
  for (const World& world : all_worlds()) {
    const double hand_length = path_length_m(world.waypoints);
    size_t full_length = 0;
    for (uint64_t seed = 1; seed <= kSeeds; ++seed) {
      const Result<World> random = with_random_path(world, seed, options);
      ASSERT_TRUE(random.ok()) << random.error();
      EXPECT_TRUE(validate(*random).ok()) << world.name << " seed " << seed;
      EXPECT_EQ(random->twins.size(), world.twins.size());
      EXPECT_EQ(random->map.polygons.size(), world.map.polygons.size());
      const std::vector<Pose2>& w = random->waypoints;
      ASSERT_EQ(w.size() % 2, 0u) << world.name << " seed " << seed;
      for (size_t k = 0; k + 1 < w.size(); k += 2) {
        EXPECT_EQ(w[k].theta, w[k + 1].theta) << "leg " << k / 2 << " turns while it drives";
        const double leg = (w[k + 1].translation() - w[k].translation()).norm();
        EXPECT_GE(leg, options.min_leg_m - 1e-9);
        EXPECT_LE(leg, options.max_leg_m + 1e-9);
        if (k + 2 < w.size()) {
          EXPECT_EQ(w[k + 1].translation(), w[k + 2].translation()) << "turn " << k / 2 << " moves";
        }
      }
      const double length = path_length_m(w);
      EXPECT_LE(length, hand_length + 1e-9) << world.name << " seed " << seed;
      if (length > hand_length - options.min_leg_m) ++full_length;
    }
    // Dead ends (no heading with room for a leg) are rare: most paths are full length.
    EXPECT_GE(full_length, kSeeds * 9 / 10) << world.name;
  }
}

// validate() checks the scan poses; this checks every centimetre of every leg.
TEST(RandomPath, NoLegComesCloserToAWallThanTheClearance) {
  const RandomPathOptions options;
  for (const World& world : all_worlds()) {
    const std::vector<Segment> walls = world.map.walls();
    for (uint64_t seed = 1; seed <= 10; ++seed) {
      const Result<std::vector<Pose2>> w = random_waypoints(world, seed, options);
      ASSERT_TRUE(w.ok()) << w.error();
      for (size_t k = 0; k + 1 < w->size(); k += 2) {
        const Eigen::Vector2d a = (*w)[k].translation();
        const Eigen::Vector2d b = (*w)[k + 1].translation();
        const int n = static_cast<int>(std::ceil((b - a).norm() / 0.01));
        for (int i = 0; i <= n; ++i) {
          const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(i) / n);
          ASSERT_GE(clearance(walls, p), options.min_clearance_m)
              << world.name << " seed " << seed << " leg " << k / 2;
        }
      }
    }
  }
}

TEST(RandomPath, LengthOptionSetsTheTotalLength) {
  const World world = shelf_aisles_world();
  RandomPathOptions options;
  options.length_m = 40.0;
  const Result<std::vector<Pose2>> w = random_waypoints(world, 3, options);
  ASSERT_TRUE(w.ok()) << w.error();
  EXPECT_LE(path_length_m(*w), 40.0 + 1e-9);
  EXPECT_GT(path_length_m(*w), 40.0 - options.min_leg_m);
}

TEST(RandomPath, BadOptionsAreRejectedNamingTheField) {
  const World world = twin_alcoves_world();
  const auto error_of = [&](const RandomPathOptions& o) {
    const Result<std::vector<Pose2>> w = random_waypoints(world, 1, o);
    return w.ok() ? std::string("accepted") : w.error();
  };
  RandomPathOptions o;
  o.length_m = -1.0;
  EXPECT_NE(error_of(o).find("length_m"), std::string::npos) << error_of(o);
  o = {};
  o.length_m = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(error_of(o).find("length_m"), std::string::npos) << error_of(o);
  o = {};
  o.min_leg_m = 0.0;
  EXPECT_NE(error_of(o).find("min_leg_m"), std::string::npos) << error_of(o);
  o = {};
  o.max_leg_m = 0.5 * o.min_leg_m;
  EXPECT_NE(error_of(o).find("max_leg_m"), std::string::npos) << error_of(o);
  o = {};
  o.min_clearance_m = -0.1;
  EXPECT_NE(error_of(o).find("min_clearance_m"), std::string::npos) << error_of(o);
}

TEST(RandomPath, WorldWithNoRoomIsRejectedNamingIt) {
  World cell;
  cell.name = "cell";
  cell.map.polygons.push_back({{0.0, 0.0}, {0.5, 0.0}, {0.5, 0.5}, {0.0, 0.5}});
  cell.waypoints = {{0.25, 0.25, 0.0}};
  const Result<std::vector<Pose2>> w = random_waypoints(cell, 1);
  ASSERT_FALSE(w.ok());
  EXPECT_NE(w.error().find("cell"), std::string::npos) << w.error();
}

}  // namespace
}  // namespace psoloc
