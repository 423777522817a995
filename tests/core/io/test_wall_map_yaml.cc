#include "core/io/wall_map_yaml.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace psoloc {
namespace {

using ::testing::HasSubstr;

constexpr const char* kRoom = R"(type: walls
unit: m
polygons:
  - [[0.0, 0.0], [4.0, 0.0], [4.0, 3.2], [0.0, 3.2]]
segments:
  - [[1.0, 1.0], [1.5, 1.0]]
)";

TEST(WallMapYaml, ParsesTheDocumentedForm) {
  auto map = parse_wall_map_yaml(kRoom, "map.yaml");
  ASSERT_TRUE(map.ok()) << map.error();
  ASSERT_EQ(map->polygons.size(), 1u);
  ASSERT_EQ(map->polygons[0].size(), 4u);
  EXPECT_EQ(map->polygons[0][2], Eigen::Vector2d(4.0, 3.2));
  ASSERT_EQ(map->segments.size(), 1u);
  EXPECT_EQ(map->segments[0].b, Eigen::Vector2d(1.5, 1.0));
}

TEST(WallMapYaml, SegmentsAndUnitAreOptionalAndUnitsConvert) {
  auto map = parse_wall_map_yaml("type: walls\npolygons:\n  - [[0, 0], [1, 0], [1, 1]]\n", "m");
  ASSERT_TRUE(map.ok()) << map.error();
  EXPECT_TRUE(map->segments.empty());
  auto cm = parse_wall_map_yaml("type: walls\nunit: cm\nsegments:\n  - [[0, 0], [250, 10]]\n", "m");
  ASSERT_TRUE(cm.ok()) << cm.error();
  EXPECT_NEAR(cm->segments[0].b.x(), 2.5, 1e-12);
  EXPECT_NEAR(cm->segments[0].b.y(), 0.1, 1e-12);
  auto mm = parse_wall_map_yaml("type: walls\nunit: mm\nsegments:\n  - [[0, 0], [1500, 0]]\n", "m");
  ASSERT_TRUE(mm.ok());
  EXPECT_NEAR(mm->segments[0].b.x(), 1.5, 1e-12);
}

TEST(WallMapYaml, ErrorsNameFileAndField) {
  const auto error = [](const std::string& text) {
    auto map = parse_wall_map_yaml(text, "map.yaml");
    EXPECT_FALSE(map.ok()) << text;
    return map.ok() ? std::string() : map.error();
  };
  EXPECT_THAT(error("type: walls\npolygons:\n  - [[0, 0], [1, 0], [1], [0, 1]]\n"),
              HasSubstr("map.yaml: polygons[0][2]: expected [x, y]"));
  EXPECT_THAT(error("type: walls\npolygons:\n  - [[0, 0], [1, 0], [1, abc]]\n"),
              HasSubstr("map.yaml: polygons[0][2].y: expected a number, got 'abc'"));
  EXPECT_THAT(error("type: walls\nunit: ft\nsegments:\n  - [[0, 0], [1, 0]]\n"),
              HasSubstr("map.yaml: unit: expected m, cm or mm, got 'ft'"));
  EXPECT_THAT(error("type: grid\n"), HasSubstr("map.yaml: type: expected 'walls'"));
  EXPECT_THAT(error("polygons: []\n"), HasSubstr("map.yaml: type: missing"));
  EXPECT_THAT(error("type: walls\nsegment:\n  - [[0, 0], [1, 0]]\n"),
              HasSubstr("unknown key 'segment'"));
  EXPECT_THAT(error("type: walls\nsegments:\n  - [[0, 0], [1, 0], [2, 0]]\n"),
              HasSubstr("map.yaml: segments[0]: expected [[x1, y1], [x2, y2]]"));
  EXPECT_THAT(error("type: walls\n"), HasSubstr("no walls"));
  EXPECT_THAT(error("type: walls\npolygons:\n  - [[0, 0], [1, 0]]\n"),
              HasSubstr("map.yaml: polygons[0]: a polygon needs at least 3 corners"));
  EXPECT_THAT(error("type: walls\npolygons: [[[0, 0], [1, 0], [1, 1]]\n"),
              HasSubstr("map.yaml: invalid YAML"));
  EXPECT_THAT(error("type: walls\nsegments:\n  - [[0, 0], [.nan, 0]]\n"),
              HasSubstr("segments[0][1].x: expected a finite number"));
}

TEST(WallMapYaml, SaveLoadRoundTripIsExact) {
  WallMap map;
  map.polygons.push_back({{0.0, 0.0}, {4.0, 0.0}, {4.0, 3.2}, {0.1 + 0.2, 3.2}});
  map.polygons.push_back({{1.0, 1.0}, {1.3, 1.0}, {1.3, 1.3}});
  map.segments.push_back({{1.0 / 3.0, -2.5e-7}, {1e6, 7.0}});
  const std::filesystem::path path =
      std::filesystem::path(::testing::TempDir()) / "psoloc_wall_map_round_trip.yaml";
  ASSERT_TRUE(save_wall_map_yaml(path, map).ok());
  auto loaded = load_wall_map_yaml(path);
  ASSERT_TRUE(loaded.ok()) << loaded.error();
  EXPECT_EQ(loaded->polygons, map.polygons);
  ASSERT_EQ(loaded->segments.size(), 1u);
  EXPECT_EQ(loaded->segments[0].a, map.segments[0].a);
  EXPECT_EQ(loaded->segments[0].b, map.segments[0].b);
  std::filesystem::remove(path);
}

TEST(WallMapYaml, MissingFileAndInvalidMapOnSave) {
  auto missing = load_wall_map_yaml("/nonexistent/psoloc/map.yaml");
  ASSERT_FALSE(missing.ok());
  EXPECT_THAT(missing.error(), HasSubstr("/nonexistent/psoloc/map.yaml"));
  const Status status = save_wall_map_yaml(
      std::filesystem::path(::testing::TempDir()) / "psoloc_empty.yaml", WallMap{});
  EXPECT_FALSE(status.ok());
}

}  // namespace
}  // namespace psoloc

namespace psoloc {
namespace {

// A 4 x 3 raster: free cells at (1,0), (2,0) and the whole top row.
OccupancyGrid small_free_space() {
  OccupancyGrid grid;
  grid.width = 4;
  grid.height = 3;
  grid.resolution_m = 0.25;
  grid.origin = Pose2(-0.5, 1.0 / 3.0, 0.0);
  grid.cells = {-1, 0, 0, -1, -1, -1, -1, -1, 0, 0, 0, 0};
  return grid;
}

TEST(WallMapYaml, FreeSpaceRoundTripsAsRuns) {
  WallMap map;
  map.polygons.push_back({{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}});
  map.free_space = small_free_space();
  const std::string text = format_wall_map_yaml(map);
  EXPECT_THAT(text, HasSubstr("runs: [1, 2, 5, 4]"));
  auto loaded = parse_wall_map_yaml(text, "m.yaml");
  ASSERT_TRUE(loaded.ok()) << loaded.error();
  ASSERT_TRUE(loaded->free_space.has_value());
  EXPECT_EQ(loaded->free_space->cells, map.free_space->cells);
  EXPECT_EQ(loaded->free_space->width, 4);
  EXPECT_EQ(loaded->free_space->height, 3);
  EXPECT_EQ(loaded->free_space->resolution_m, 0.25);
  EXPECT_EQ(loaded->free_space->origin.y, 1.0 / 3.0);
  // A map without one stays without one.
  map.free_space.reset();
  auto plain = parse_wall_map_yaml(format_wall_map_yaml(map), "m.yaml");
  ASSERT_TRUE(plain.ok()) << plain.error();
  EXPECT_FALSE(plain->free_space.has_value());
}

TEST(WallMapYaml, FreeSpaceErrorsNameTheField) {
  const std::string head = "type: walls\nsegments:\n  - [[0, 0], [1, 0]]\nfree_space:\n";
  const auto error = [&](const std::string& body) {
    auto r = parse_wall_map_yaml(head + body, "m.yaml");
    return r.ok() ? std::string("ok") : r.error();
  };
  const std::string good_head = "  resolution: 0.1\n  origin: [0, 0, 0]\n  size: [2, 2]\n";
  EXPECT_THAT(error(good_head + "  runs: [1, 3]\n"), "ok");
  EXPECT_THAT(error(good_head + "  runs: [1, 2]\n"),
              HasSubstr("m.yaml: free_space.runs: cover 3 cells, expected width x height = 4"));
  EXPECT_THAT(error(good_head + "  runs: [1, 5]\n"), HasSubstr("free_space.runs[1]"));
  EXPECT_THAT(error(good_head + "  runs: [1, -3]\n"), HasSubstr("free_space.runs[1]"));
  EXPECT_THAT(error(good_head + "  runs: [4]\n"), HasSubstr("free_space: no free cell"));
  EXPECT_THAT(error("  resolution: 0\n  origin: [0, 0, 0]\n  size: [2, 2]\n  runs: [0, 4]\n"),
              HasSubstr("free_space.resolution: must be > 0"));
  EXPECT_THAT(error("  resolution: 0.1\n  origin: [0, 0]\n  size: [2, 2]\n  runs: [0, 4]\n"),
              HasSubstr("free_space.origin: expected [x, y, yaw]"));
  EXPECT_THAT(error("  resolution: 0.1\n  origin: [0, 0, 0]\n  size: [0, 2]\n  runs: []\n"),
              HasSubstr("free_space.size"));
  EXPECT_THAT(error(good_head + "  runs: [0, 4]\n  colour: red\n"),
              HasSubstr("free_space: unknown key 'colour'"));
}

}  // namespace
}  // namespace psoloc
