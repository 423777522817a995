#include "core/io/map_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/distance/nearest_wall_distance.h"
#include "core/map/search_space.h"
#include "tests/support/shared_data.h"

namespace psoloc {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

class MapFile : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::path(::testing::TempDir()) / (std::string("psoloc_map_file_") + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name, std::ios::binary) << text;
    return dir_ / name;
  }
  fs::path dir_;
};

TEST_F(MapFile, DetectsAWallMap) {
  auto map = load_map(write("room.yaml",
                            "# a room\ntype: walls\nunit: m\npolygons:\n"
                            "  - [[0.0, 0.0], [4.0, 0.0], [4.0, 3.2], [0.0, 3.2]]\n"));
  ASSERT_TRUE(map.ok()) << map.error();
  ASSERT_TRUE(is_wall_map(*map));
  EXPECT_EQ(std::get<WallMap>(*map).polygons.size(), 1u);
}

TEST_F(MapFile, DetectsAMapServerGrid) {
  write("g.pgm", std::string("P5\n2 1\n255\n") + '\0' + '\xff');
  auto map = load_map(write("g.yaml", "image: g.pgm\nresolution: 0.5\norigin: [0, 0, 0]\n"));
  ASSERT_TRUE(map.ok()) << map.error();
  ASSERT_FALSE(is_wall_map(*map));
  const auto& grid = std::get<OccupancyGrid>(*map);
  EXPECT_EQ(grid.cells, (std::vector<int8_t>{100, 0}));
}

TEST_F(MapFile, UnknownContentIsAClearError) {
  auto other = load_map(write("x.yaml", "name: not a map\n"));
  ASSERT_FALSE(other.ok());
  EXPECT_THAT(other.error(), HasSubstr("x.yaml: not a map file"));
  EXPECT_THAT(other.error(), HasSubstr("'image:'"));
  EXPECT_THAT(other.error(), HasSubstr("type: walls"));
  EXPECT_THAT(load_map(write("t.yaml", "type: lanes\n")).error(),
              HasSubstr("t.yaml: type: unknown map type 'lanes'"));
  EXPECT_THAT(load_map(write("bad.yaml", "type: [walls\n")).error(), HasSubstr("invalid YAML"));
  EXPECT_THAT(load_map(dir_ / "none.yaml").error(), HasSubstr("cannot open"));
  // The wall-map reader's field errors come through.
  EXPECT_THAT(load_map(write("w.yaml", "type: walls\nsegments:\n  - [[0, 0], [1]]\n")).error(),
              HasSubstr("w.yaml: segments[0][1]: expected [x, y]"));
}

TEST_F(MapFile, SaveAndLoadBothKinds) {
  WallMap walls;
  walls.polygons.push_back({{0.0, 0.0}, {4.0, 0.0}, {4.0, 3.2}, {0.0, 3.2}});
  walls.segments.push_back({{1.0, 1.0}, {1.5, 1.0}});
  ASSERT_TRUE(save_map(dir_ / "walls.yaml", Map(walls)).ok());
  auto loaded_walls = load_map(dir_ / "walls.yaml");
  ASSERT_TRUE(loaded_walls.ok()) << loaded_walls.error();
  EXPECT_EQ(std::get<WallMap>(*loaded_walls).polygons, walls.polygons);

  OccupancyGrid grid;
  grid.width = 2;
  grid.height = 2;
  grid.resolution_m = 0.25;
  grid.cells = {0, 100, -1, 0};
  ASSERT_TRUE(save_map(dir_ / "grid.yaml", Map(grid)).ok());
  auto loaded_grid = load_map(dir_ / "grid.yaml");
  ASSERT_TRUE(loaded_grid.ok()) << loaded_grid.error();
  EXPECT_EQ(std::get<OccupancyGrid>(*loaded_grid).cells, grid.cells);
}

TEST(MapFileShared, IntelLoadsAndBuildsEveryDistanceMode) {
  PSOLOC_REQUIRE_SHARED_FILE("data/maps/intel.yaml");
  auto map = load_map(::psoloc::testing::shared_file("data/maps/intel.yaml"));
  ASSERT_TRUE(map.ok()) << map.error();
  ASSERT_FALSE(is_wall_map(*map));
  const auto space = make_search_space(*map);
  EXPECT_GT(space->area_m2(), 100.0);
  Rng rng(9);
  const Eigen::Vector2d p = space->sample(rng);
  EXPECT_TRUE(space->contains(p));
  double reference = -1.0;
  for (DistanceMode mode : {DistanceMode::kExactSegments, DistanceMode::kDistanceField,
                            DistanceMode::kEquidistantPoints}) {
    DistanceConfig config;
    config.mode = mode;
    config.field_resolution_m = 0.0505;  // the grid's: field nodes on cell centres
    auto distance = make_nearest_wall_distance(*map, config);
    ASSERT_TRUE(distance.ok()) << distance.error();
    const double d = (*distance)->distance(p);
    if (reference < 0.0) reference = d;
    EXPECT_NEAR(d, reference, 0.0505) << to_string(mode);
  }
}

}  // namespace
}  // namespace psoloc
