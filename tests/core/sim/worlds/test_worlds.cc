// The catalog's worlds: sane geometry, repetition that is really there, and a
// unique observation that really comes (except where the world says it never does).

#include "core/sim/worlds/worlds.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "core/localize/localizer_config.h"
#include "core/map/search_space.h"
#include "core/sim/lidar_simulator.h"

namespace psoloc {
namespace {

const std::vector<LidarLayout>& sensors() {
  static const std::vector<LidarLayout> layouts = {pepper_lidar_layout(), single270_lidar_layout()};
  return layouts;
}

// True when the image of segment s under t lies on some wall of the map.
bool maps_onto_a_wall(const WallMap& map, const Segment& s, const Pose2& t) {
  const Eigen::Vector2d a = t * s.a;
  const Eigen::Vector2d b = t * s.b;
  for (const Segment& wall : map.walls()) {
    if (distance_to_segment(a, wall) < 1e-9 && distance_to_segment(b, wall) < 1e-9) return true;
  }
  return false;
}

TEST(Worlds, NamesAreUniqueAndFindable) {
  const std::vector<std::string> names = world_names();
  EXPECT_GE(names.size(), 4u);
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()).size(), names.size());
  for (const std::string& name : names) {
    const Result<World> world = world_by_name(name);
    ASSERT_TRUE(world.ok()) << world.error();
    EXPECT_EQ(world->name, name);
    EXPECT_FALSE(world->summary.empty());
  }
}

TEST(Worlds, UnknownNameListsTheKnownOnes) {
  const Result<World> world = world_by_name("atlantis");
  ASSERT_FALSE(world.ok());
  EXPECT_NE(world.error().find("atlantis"), std::string::npos);
  for (const std::string& name : world_names()) {
    EXPECT_NE(world.error().find(name), std::string::npos) << world.error();
  }
}

TEST(Worlds, EveryPathStaysInFreeSpaceAwayFromWalls) {
  for (const World& world : all_worlds()) {
    EXPECT_TRUE(validate(world).ok()) << validate(world).error();
    EXPECT_GE(world_path_steps(world).size(), 20u) << world.name;
  }
}

TEST(Worlds, TwinsAreRigidLookAlikesAtTheStart) {
  // Every world with repeated structure starts where at least one twin sees the
  // same as the truth, for the short-range sensor at least.
  for (const World& world : all_worlds()) {
    if (world.twins.empty()) continue;
    const Pose2 start = world_path_steps(world).front();
    bool some_twin_alike = false;
    for (const Pose2& twin : world.twins) {
      some_twin_alike =
          some_twin_alike || scans_look_alike(world, pepper_lidar_layout(), start, twin * start);
    }
    EXPECT_TRUE(some_twin_alike || world.name == "paper_room") << world.name;
  }
}

TEST(Worlds, SymmetricRectangleIsExactlySymmetric) {
  const World world = twin_rectangle_world();
  ASSERT_EQ(world.twins.size(), 1u);
  for (const Segment& wall : world.map.walls()) {
    EXPECT_TRUE(maps_onto_a_wall(world.map, wall, world.twins.front()));
  }
  for (const LidarLayout& layout : sensors()) {
    EXPECT_FALSE(first_unique_step(world, layout).has_value()) << layout.name;
  }
}

TEST(Worlds, RepeatedStructureRepeats) {
  // The door pattern maps onto itself under the pitch shift and the half turn,
  // away from the corridor's ends; the office rooms under the room shift.
  const World corridor = door_corridor_world();
  const Pose2 pitch(3.0, 0.0, 0.0);
  size_t mapped = 0, middle = 0;
  for (const Segment& wall : corridor.map.walls()) {
    const double mid_x = 0.5 * (wall.a.x() + wall.b.x());
    if (mid_x < 4.0 || mid_x > 26.0) continue;
    ++middle;
    mapped += maps_onto_a_wall(corridor.map, wall, pitch) &&
              maps_onto_a_wall(corridor.map, wall, Pose2(30.0, 2.0, kPi));
  }
  EXPECT_GT(middle, 30u);
  EXPECT_EQ(mapped, middle);

  const World office = office_world();
  size_t room_walls = 0;
  for (const Segment& wall : office.map.segments) {
    if (wall.a.y() < 5.0 || wall.a.x() > 9.0 || wall.b.x() > 9.0) continue;  // rooms 1-2
    ++room_walls;
    EXPECT_TRUE(maps_onto_a_wall(office.map, wall, Pose2(4.5, 0.0, 0.0)));
  }
  EXPECT_GE(room_walls, 3u);
}

TEST(Worlds, EachDisambiguableWorldStartsAmbiguousAndLaterIsUnique) {
  for (const World& world : all_worlds()) {
    for (const LidarLayout& layout : sensors()) {
      const std::optional<size_t> unique = first_unique_step(world, layout);
      const size_t steps = world_path_steps(world).size();
      std::printf("%-16s %-10s first unique step %s of %zu\n", world.name.c_str(),
                  layout.name.c_str(), unique ? std::to_string(*unique).c_str() : "never", steps);
      if (world.name == "twin_rectangle") continue;
      ASSERT_TRUE(unique.has_value()) << world.name << " / " << layout.name;
      // Enough path after it to score coverage on.
      EXPECT_LE(*unique + 10, steps) << world.name << " / " << layout.name;
    }
  }
  // Short-range sensors start ambiguous in every repeated world.
  for (const World& world :
       {twin_alcoves_world(), door_corridor_world(), office_world(), shelf_aisles_world()}) {
    EXPECT_GT(first_unique_step(world, pepper_lidar_layout()).value_or(0), 0u) << world.name;
  }
  // A wide laser too in the corridor, the office and the warehouse, whose repetition
  // outlasts its range.
  for (const World& world : {door_corridor_world(), office_world(), shelf_aisles_world()}) {
    EXPECT_GT(first_unique_step(world, single270_lidar_layout()).value_or(0), 0u) << world.name;
  }
}

TEST(Worlds, EveryTwinIsBrokenBySomeWall) {
  // What makes a world disambiguable: for each twin, some wall whose image is no
  // wall. The rectangle has none.
  for (const World& world : all_worlds()) {
    for (const Pose2& twin : world.twins) {
      bool broken = false;
      for (const Segment& wall : world.map.walls()) {
        broken = broken || !maps_onto_a_wall(world.map, wall, twin);
      }
      EXPECT_EQ(broken, world.name != "twin_rectangle") << world.name;
    }
  }
}

TEST(Worlds, TheShelfRowsRepeatAtTheAislePitch) {
  // Every shelf wall maps onto a shelf wall under the pitch shift (the rows but the
  // last) and under the half turn; the hall's walls and the door and dock do not,
  // which is what breaks the twins.
  const World warehouse = shelf_aisles_world();
  ASSERT_EQ(warehouse.map.polygons.size(), 5u);  // the hall and four rows
  const Pose2 pitch(2.8, 0.0, 0.0);
  const Pose2 half_turn(14.0, 10.0, kPi);
  size_t shelf_walls = 0;
  for (size_t row = 1; row < warehouse.map.polygons.size(); ++row) {
    const Polygon& corners = warehouse.map.polygons[row];
    for (size_t i = 0; i < corners.size(); ++i) {
      const Segment wall{corners[i], corners[(i + 1) % corners.size()]};
      ++shelf_walls;
      EXPECT_TRUE(maps_onto_a_wall(warehouse.map, wall, half_turn)) << "row " << row;
      if (row + 1 < warehouse.map.polygons.size()) {
        EXPECT_TRUE(maps_onto_a_wall(warehouse.map, wall, pitch)) << "row " << row;
      }
    }
  }
  EXPECT_EQ(shelf_walls, 16u);
  // Every twin puts the start in an aisle that looks exactly the same (every beam
  // within 1 mm), with both sensors.
  const Pose2 start = world_path_steps(warehouse).front();
  for (const Pose2& twin : warehouse.twins) {
    for (const LidarLayout& layout : sensors()) {
      EXPECT_TRUE(scans_look_alike(warehouse, layout, start, twin * start, {0.001, 1}))
          << layout.name << " twin " << twin.x << " " << twin.y << " " << twin.theta;
    }
  }
}

TEST(Worlds, TheWarehousesDockAndDoorAreWhatMakeItUnique) {
  // Without the dock and the door the hall is half-turn symmetric: the path's start
  // and its half-turn twin never differ.
  World warehouse = shelf_aisles_world();
  warehouse.map.polygons.front() = {{0.0, 0.0}, {14.0, 0.0}, {14.0, 10.0}, {0.0, 10.0}};
  for (const LidarLayout& layout : sensors()) {
    EXPECT_FALSE(first_unique_step(warehouse, layout).has_value()) << layout.name;
  }
}

TEST(Worlds, TheCorridorsChamferIsWhatMakesItUnique) {
  // Square off the east end: the corridor is then half-turn symmetric and the
  // door pattern never tells the robot where it is.
  World corridor = door_corridor_world();
  Polygon& walls = corridor.map.polygons.front();
  const auto chamfer_start = std::find_if(walls.begin(), walls.end(), [](const Eigen::Vector2d& c) {
    return c.x() == 30.0 && c.y() > 0.0;
  });
  ASSERT_NE(chamfer_start, walls.end());
  *chamfer_start = {30.0, 2.0};
  walls.erase(chamfer_start + 1);
  for (const LidarLayout& layout : sensors()) {
    EXPECT_FALSE(first_unique_step(corridor, layout).has_value()) << layout.name;
  }
}

// Can the data tell the corridor's doors apart at +-5 % range noise, or is
// AMBIGUOUS the honest answer there? The log-likelihood ratio an exact range model
// gives between the path and its half-turn twin (the look-alike only the chamfer
// breaks): the simulator's noise is uniform within +-pcl of the range (sd = pcl * r
// / sqrt 3), summed over the beams that return in both scans along the path. It
// is far above the dominance margin with both sensors (about 145 nats with Pepper,
// 1100 with one 270 deg laser, against ln 1000 = 6.9), so the data can decide: a
// localizer that stays AMBIGUOUS there throws evidence away (issue 10; the default
// held the twin at 3-4 nats).
TEST(Worlds, TheCorridorsDoorsCanBeToldApartAtFivePercentNoise) {
  const World corridor = door_corridor_world();
  const RayWorld rays = RayWorld::from_walls(corridor.map);
  const Pose2 half_turn(30.0, 2.0, kPi);
  ASSERT_NE(std::find_if(corridor.twins.begin(), corridor.twins.end(),
                         [&](const Pose2& t) {
                           return std::abs(t.x - half_turn.x) < 1e-9 &&
                                  std::abs(t.y - half_turn.y) < 1e-9 &&
                                  std::abs(angle_diff(t.theta, half_turn.theta)) < 1e-9;
                         }),
            corridor.twins.end());
  constexpr double kPcl = 0.05;
  const double margin = default_preset().global.dominance_nats;
  for (const LidarLayout& layout : sensors()) {
    double llr = 0.0;
    for (const Pose2& p : world_path_steps(corridor)) {
      const Scan truth = simulate_scan(rays, p, layout);
      const Scan twin = simulate_scan(rays, half_turn * p, layout);
      for (size_t l = 0; l < truth.lasers.size(); ++l) {
        for (size_t i = 0; i < truth.lasers[l].ranges_m.size(); ++i) {
          if (!truth.lasers[l].is_return(i) || !twin.lasers[l].is_return(i)) continue;
          const double r = truth.lasers[l].ranges_m[i];
          const double sd = kPcl * r / std::sqrt(3.0);
          const double d = r - twin.lasers[l].ranges_m[i];
          llr += d * d / (2.0 * sd * sd);
        }
      }
    }
    EXPECT_GT(llr, 10.0 * margin) << layout.name;
  }
}

}  // namespace
}  // namespace psoloc
