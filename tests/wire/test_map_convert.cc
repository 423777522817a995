#include "wire/map_convert.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "tests/support/proto_messages.h"
#include "tests/support/wall_map_fixture.h"

namespace psoloc {
namespace {

TEST(MapConvert, WallMapRoundTrip) {
  WallMap walls;
  walls.polygons = {{{0, 0}, {4, 0}, {4, 3}, {0, 3}}, {{1, 1}, {1.5, 1}, {1.5, 1.5}}};
  walls.segments = {Segment{{2, 2}, {3, 2.5}}};
  const v1::Map proto = to_proto(Map(walls), "lab");
  EXPECT_EQ(proto.name(), "lab");
  Result<Map> back = from_proto(proto);
  ASSERT_TRUE(back.ok()) << back.error();
  const auto& w = std::get<WallMap>(*back);
  EXPECT_EQ(w.polygons, walls.polygons);
  ASSERT_EQ(w.segments.size(), 1U);
  EXPECT_EQ(w.segments[0].a, walls.segments[0].a);
  EXPECT_EQ(w.segments[0].b, walls.segments[0].b);
  const v1::MapInfo info = map_info(proto);
  EXPECT_EQ(info.kind(), "walls");
  EXPECT_EQ(info.walls(), 8U);  // 4 + 3 polygon edges + 1 segment
}

TEST(MapConvert, WallMapFreeSpaceRoundTripAndErrors) {
  const WallMap walls = testing::wall_with_free_space();
  const OccupancyGrid free = *walls.free_space;
  v1::Map proto = to_proto(Map(walls), "lab");
  ASSERT_TRUE(proto.walls().has_free_space());
  Result<Map> back = from_proto(proto);
  ASSERT_TRUE(back.ok()) << back.error();
  const auto& w = std::get<WallMap>(*back);
  ASSERT_TRUE(w.free_space.has_value());
  EXPECT_EQ(w.free_space->cells, free.cells);
  EXPECT_EQ(w.free_space->origin.x, -1.0);
  EXPECT_EQ(map_size(proto).cells, 6U);
  proto.mutable_walls()->mutable_free_space()->set_resolution(-1.0);
  Result<Map> bad = from_proto(proto);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().find("map.walls.free_space.resolution"), std::string::npos) << bad.error();
  proto.mutable_walls()->mutable_free_space()->set_resolution(0.1);
  proto.mutable_walls()->mutable_free_space()->set_cells(std::string(6, '\xff'));
  Result<Map> none_free = from_proto(proto);
  ASSERT_FALSE(none_free.ok());
  EXPECT_NE(none_free.error().find("free_space: no free cell"), std::string::npos)
      << none_free.error();
}

TEST(MapConvert, GridRoundTrip) {
  OccupancyGrid grid;
  grid.width = 3;
  grid.height = 2;
  grid.resolution_m = 0.1;
  grid.origin = Pose2(-1.0, 2.0, 0.25);
  grid.cells = {0, 100, -1, 50, 0, 0};
  grid.occupied_threshold = 70;
  grid.free_threshold = 10;
  const v1::Map proto = to_proto(Map(grid), "g");
  Result<Map> back = from_proto(proto);
  ASSERT_TRUE(back.ok()) << back.error();
  const auto& g = std::get<OccupancyGrid>(*back);
  EXPECT_EQ(g.width, 3);
  EXPECT_EQ(g.height, 2);
  EXPECT_EQ(g.resolution_m, 0.1);
  EXPECT_EQ(g.origin, grid.origin);
  EXPECT_EQ(g.cells, grid.cells);
  EXPECT_EQ(g.occupied_threshold, 70);
  EXPECT_EQ(g.free_threshold, 10);
  EXPECT_EQ(map_info(proto).kind(), "grid");
  EXPECT_EQ(map_size(proto).cells, 6U);
}

TEST(MapConvert, GridZeroThresholdsTakeDefaults) {
  Result<Map> map = from_proto(testing::grid_map());
  ASSERT_TRUE(map.ok()) << map.error();
  EXPECT_EQ(std::get<OccupancyGrid>(*map).occupied_threshold, 65);
  EXPECT_EQ(std::get<OccupancyGrid>(*map).free_threshold, 20);
}

struct BadMap {
  const char* label;
  std::function<v1::Map()> make;
  const char* message;
};

TEST(MapConvert, EachInvalidFieldIsNamed) {
  using testing::grid_map;
  using testing::room_map;
  const std::vector<BadMap> cases = {
      {"no kind",
       [] {
         v1::Map m;
         m.set_name("x");
         return m;
       },
       "map has neither walls nor grid"},
      {"empty walls",
       [] {
         v1::Map m;
         m.mutable_walls();
         return m;
       },
       "map.walls has no polygons and no segments"},
      {"2-corner polygon",
       [] {
         v1::Map m = room_map();
         m.mutable_walls()->mutable_polygons(0)->mutable_corners()->DeleteSubrange(2, 2);
         return m;
       },
       "map.walls.polygons[0] has 2 corners, must be >= 3"},
      {"NaN corner",
       [] {
         v1::Map m = room_map();
         m.mutable_walls()->mutable_polygons(0)->mutable_corners(2)->set_x(std::nan(""));
         return m;
       },
       "map.walls.polygons[0].corners[2].x is NaN"},
      {"repeated corner",
       [] {
         v1::Map m = room_map();
         *m.mutable_walls()->mutable_polygons(0)->mutable_corners(2) =
             m.walls().polygons(0).corners(1);
         return m;
       },
       "map.walls.polygons[0].corners[2] repeats the previous corner (a zero-length wall)"},
      {"zero-length segment",
       [] {
         v1::Map m = room_map();
         m.mutable_walls()->add_segments();
         return m;
       },
       "map.walls.segments[0] has zero length"},
      {"negative resolution",
       [] {
         v1::Map m = grid_map();
         m.mutable_grid()->set_resolution(-0.05);
         return m;
       },
       "map.grid.resolution is -0.05, must be > 0"},
      {"cells size",
       [] {
         v1::Map m = grid_map();
         m.mutable_grid()->set_cells(std::string(10, '\0'));
         return m;
       },
       "map.grid.cells has 10 bytes, expected width x height = 12"},
      {"zero width",
       [] {
         v1::Map m = grid_map();
         m.mutable_grid()->set_width(0);
         return m;
       },
       "map.grid.width is 0, must be in 1..2147483647"},
      {"cell value",
       [] {
         v1::Map m = grid_map();
         (*m.mutable_grid()->mutable_cells())[4] = static_cast<char>(101);
         return m;
       },
       "map.grid.cells[4] is 101, must be -1 (unknown) or 0..100"},
      {"NaN origin",
       [] {
         v1::Map m = grid_map();
         m.mutable_grid()->mutable_origin()->set_theta(std::nan(""));
         return m;
       },
       "map.grid.origin.theta is NaN"},
      {"thresholds crossed",
       [] {
         v1::Map m = grid_map();
         m.mutable_grid()->set_free_threshold(80);
         return m;
       },
       "map.grid.free_threshold (80) must be < occupied_threshold (65)"},
      {"threshold over 100",
       [] {
         v1::Map m = grid_map();
         m.mutable_grid()->set_occupied_threshold(101);
         return m;
       },
       "map.grid.occupied_threshold is 101, must be <= 100 (percent)"},
  };
  for (const BadMap& c : cases) {
    Result<Map> converted = from_proto(c.make());
    ASSERT_FALSE(converted.ok()) << c.label;
    EXPECT_EQ(converted.error(), c.message) << c.label;
  }
}

}  // namespace
}  // namespace psoloc
