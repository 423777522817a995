#include "core/io/map_server_map.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/io/pgm_image.h"
#include "core/io/png_image.h"
#include "tests/support/shared_data.h"

namespace psoloc {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

// A fresh folder per test for the fixture files written at run time.
class MapServerMap : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::path(::testing::TempDir()) / (std::string("psoloc_map_server_") + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const std::string& name, const std::string& bytes) const {
    const fs::path path = dir_ / name;
    std::ofstream out(path, std::ios::binary);
    out << bytes;
    return path;
  }
  // P5 image, rows top first.
  fs::path write_p5(const std::string& name, int w, int h, const std::vector<uint8_t>& v) const {
    std::string bytes =
        "P5\n# made by the test\n" + std::to_string(w) + " " + std::to_string(h) + "\n255\n";
    bytes.append(v.begin(), v.end());
    return write(name, bytes);
  }
  fs::path write_yaml(const std::string& image, const std::string& extra = "") const {
    return write("map.yaml", "image: " + image +
                                 "\nresolution: 0.1\norigin: [1.5, -2.0, 0.0]\nnegate: 0\n"
                                 "occupied_thresh: 0.65\nfree_thresh: 0.196\n" +
                                 extra);
  }
  Result<OccupancyGrid> load(const fs::path& yaml) const { return load_map_server_map(yaml); }

  fs::path dir_;
};

// Cells of a grid row (grid row 0 is the image's bottom row).
std::vector<int> row_of(const OccupancyGrid& grid, int row) {
  std::vector<int> out;
  for (int col = 0; col < grid.width; ++col) out.push_back(grid.at(col, row));
  return out;
}

TEST_F(MapServerMap, TrinaryP5WithRowFlipAndMetadata) {
  // Top row: black (occupied), white (free), 205 grey (unknown).
  // Bottom row: white, white, black.
  write_p5("map.pgm", 3, 2, {0, 255, 205, 254, 255, 0});
  auto grid = load(write_yaml("map.pgm"));
  ASSERT_TRUE(grid.ok()) << grid.error();
  EXPECT_EQ(grid->width, 3);
  EXPECT_EQ(grid->height, 2);
  EXPECT_DOUBLE_EQ(grid->resolution_m, 0.1);
  EXPECT_DOUBLE_EQ(grid->origin.x, 1.5);
  EXPECT_DOUBLE_EQ(grid->origin.y, -2.0);
  EXPECT_EQ(grid->occupied_threshold, 65);
  EXPECT_EQ(grid->free_threshold, 20);
  EXPECT_EQ(row_of(*grid, 0), (std::vector<int>{0, 0, 100}));   // the image's bottom row
  EXPECT_EQ(row_of(*grid, 1), (std::vector<int>{100, 0, -1}));  // the image's top row
  // The bottom-left cell is at the origin.
  EXPECT_NEAR(grid->cell_center(0, 0).x(), 1.55, 1e-12);
  EXPECT_NEAR(grid->cell_center(0, 0).y(), -1.95, 1e-12);
}

TEST_F(MapServerMap, NegateSwapsBlackAndWhite) {
  write_p5("map.pgm", 3, 1, {0, 255, 128});
  auto grid = load(write_yaml("map.pgm"));
  ASSERT_TRUE(grid.ok());
  EXPECT_EQ(row_of(*grid, 0), (std::vector<int>{100, 0, -1}));
  write("map.yaml",
        "image: map.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 1\noccupied_thresh: 0.65\n"
        "free_thresh: 0.196\n");
  auto negated = load(dir_ / "map.yaml");
  ASSERT_TRUE(negated.ok()) << negated.error();
  EXPECT_EQ(row_of(*negated, 0), (std::vector<int>{0, 100, -1}));
}

TEST_F(MapServerMap, ThresholdsAreStrict) {
  // p = (255 - v) / 255: v = 51 -> p = 0.8; v = 204 -> p = 0.2.
  write_p5("map.pgm", 4, 1, {50, 51, 204, 205});
  write("map.yaml",
        "image: map.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.79\n"
        "free_thresh: 0.2\n");
  auto grid = load(dir_ / "map.yaml");
  ASSERT_TRUE(grid.ok()) << grid.error();
  // 0.804 > 0.79 occupied, 0.8 > 0.79 occupied, 0.2 not < 0.2 unknown, 0.196 free.
  EXPECT_EQ(row_of(*grid, 0), (std::vector<int>{100, 100, -1, 0}));
  EXPECT_EQ(grid->occupied_threshold, 79);
  EXPECT_EQ(grid->free_threshold, 20);
}

TEST_F(MapServerMap, ScaleModeInterpolatesAndHonoursTransparency) {
  // free 0.2, occupied 0.8. v = 128: p = 0.498, 99 * (0.298 / 0.6) = 49.2 -> 49.
  // v = 60: p = 0.7647 -> 93.2 -> 93. Grey + alpha: alpha 0 in between -> unknown.
  Image8 image;
  image.width = 5;
  image.height = 1;
  image.channels = 2;
  image.pixels = {128, 255, 60, 255, 128, 0, 0, 0, 255, 0};
  ASSERT_TRUE(write_png(dir_ / "map.png", image).ok());
  write("map.yaml",
        "image: map.png\nmode: scale\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 0\n"
        "occupied_thresh: 0.8\nfree_thresh: 0.2\n");
  auto grid = load(dir_ / "map.yaml");
  ASSERT_TRUE(grid.ok()) << grid.error();
  // Transparent black is still occupied and transparent white still free.
  EXPECT_EQ(row_of(*grid, 0), (std::vector<int>{49, 93, -1, 100, 0}));
}

TEST_F(MapServerMap, RawModeIsTheValueAndAbove100IsUnknown) {
  write_p5("map.pgm", 5, 1, {0, 50, 100, 101, 255});
  write("map.yaml",
        "image: map.pgm\nmode: raw\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 0\n"
        "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  auto grid = load(dir_ / "map.yaml");
  ASSERT_TRUE(grid.ok()) << grid.error();
  EXPECT_EQ(row_of(*grid, 0), (std::vector<int>{0, 50, 100, -1, -1}));
  write("map.yaml",
        "image: map.pgm\nmode: raw\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 1\n"
        "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  auto negated = load(dir_ / "map.yaml");
  ASSERT_TRUE(negated.ok());
  EXPECT_EQ(row_of(*negated, 0), (std::vector<int>{-1, -1, -1, -1, 0}));  // 255 - v
}

TEST_F(MapServerMap, OriginYawIsKept) {
  write_p5("map.pgm", 2, 2, {0, 0, 0, 0});
  write("map.yaml",
        "image: map.pgm\nresolution: 1.0\norigin: [1.0, 2.0, 1.5707963267948966]\n"
        "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
  auto grid = load(dir_ / "map.yaml");
  ASSERT_TRUE(grid.ok()) << grid.error();
  EXPECT_DOUBLE_EQ(grid->origin.theta, 1.5707963267948966);
  // Cell (1, 0) centre: local (1.5, 0.5) rotated by 90 degrees -> (-0.5, 1.5) + origin.
  EXPECT_NEAR(grid->cell_center(1, 0).x(), 0.5, 1e-12);
  EXPECT_NEAR(grid->cell_center(1, 0).y(), 3.5, 1e-12);
}

TEST_F(MapServerMap, P2WithCommentsAndSmallMaxval) {
  write("map.pgm", "P2\n# a comment\n3 # width\n2\n# maxval next\n15\n0 15 7\n15 # c\n 15 0\n");
  auto grid = load(write_yaml("map.pgm"));
  ASSERT_TRUE(grid.ok()) << grid.error();
  // Maxval 15 rescales to 0..255: 7 -> 119, p = 0.533 -> unknown.
  EXPECT_EQ(row_of(*grid, 1), (std::vector<int>{100, 0, -1}));
  EXPECT_EQ(row_of(*grid, 0), (std::vector<int>{0, 0, 100}));
}

TEST_F(MapServerMap, PngColourIsTheMeanOfRgb) {
  for (int channels : {1, 3, 4}) {
    Image8 image;
    image.width = 3;
    image.height = 1;
    image.channels = channels;
    if (channels == 1) image.pixels = {0, 255, 200};
    // RGB (255, 0, 0) -> mean 85 -> p = 0.667 -> occupied; (255, 255, 240) -> free;
    // (250, 100, 250) -> mean 200 -> p = 0.216 -> unknown.
    if (channels == 3) image.pixels = {255, 0, 0, 255, 255, 240, 250, 100, 250};
    if (channels == 4) image.pixels = {255, 0, 0, 0, 255, 255, 240, 9, 250, 100, 250, 255};
    ASSERT_TRUE(write_png(dir_ / "map.png", image).ok());
    auto grid = load(write_yaml("map.png"));
    ASSERT_TRUE(grid.ok()) << grid.error();
    EXPECT_EQ(row_of(*grid, 0), (std::vector<int>{100, 0, -1})) << channels << " channels";
  }
}

TEST_F(MapServerMap, AbsoluteImagePath) {
  const fs::path image = write_p5("elsewhere.pgm", 1, 1, {0});
  auto grid = load(write_yaml(image.string()));
  ASSERT_TRUE(grid.ok()) << grid.error();
  EXPECT_EQ(grid->at(0, 0), 100);
}

TEST_F(MapServerMap, ErrorsNameTheFieldAndFile) {
  auto missing_image = load(write_yaml("nothere.pgm"));
  ASSERT_FALSE(missing_image.ok());
  EXPECT_THAT(missing_image.error(), HasSubstr("map.yaml: image: cannot open"));
  EXPECT_THAT(missing_image.error(), HasSubstr("nothere.pgm"));

  write_p5("map.pgm", 2, 2, {0, 0, 0, 0});
  write("bad.yaml", "image: map.pgm\nresolution: -0.05\norigin: [0, 0, 0]\n");
  auto bad_resolution = load(dir_ / "bad.yaml");
  ASSERT_FALSE(bad_resolution.ok());
  EXPECT_THAT(bad_resolution.error(), HasSubstr("bad.yaml: resolution: expected a number > 0"));

  write("bad.yaml", "image: map.pgm\nresolution: fine\norigin: [0, 0, 0]\n");
  EXPECT_THAT(load(dir_ / "bad.yaml").error(), HasSubstr("resolution: expected a number"));
  write("bad.yaml", "image: map.pgm\nresolution: 0.1\norigin: [0, 0]\n");
  EXPECT_THAT(load(dir_ / "bad.yaml").error(), HasSubstr("origin: expected [x, y, yaw]"));
  write("bad.yaml", "image: map.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nmode: fancy\n");
  EXPECT_THAT(load(dir_ / "bad.yaml").error(), HasSubstr("mode: expected trinary, scale or raw"));
  write("bad.yaml", "image: map.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: maybe\n");
  EXPECT_THAT(load(dir_ / "bad.yaml").error(), HasSubstr("negate"));
  write("bad.yaml", "image: map.pgm\nresolution: 0.1\norigin: [0, 0, 0]\noccupied_thresh: 1.5\n");
  EXPECT_THAT(load(dir_ / "bad.yaml").error(), HasSubstr("occupied_thresh"));
  write("bad.yaml", "resolution: 0.1\norigin: [0, 0, 0]\n");
  EXPECT_THAT(load(dir_ / "bad.yaml").error(), HasSubstr("image: missing"));

  write("short.pgm", "P5\n4 4\n255\nabc");
  auto truncated = load(write_yaml("short.pgm"));
  ASSERT_FALSE(truncated.ok());
  EXPECT_THAT(truncated.error(), HasSubstr("short.pgm: truncated pixel data"));

  write("short2.pgm", "P2\n2 2\n255\n0 0 0\n");
  EXPECT_THAT(load(write_yaml("short2.pgm")).error(), HasSubstr("short2.pgm: truncated"));

  write("map.jpg", "not an image at all");
  EXPECT_THAT(load(write_yaml("map.jpg")).error(), HasSubstr("not a PGM (P2/P5) or PNG"));

  write("corrupt.png", std::string("\x89PNG\r\n\x1a\n", 8) + "garbage");
  EXPECT_THAT(load(write_yaml("corrupt.png")).error(), HasSubstr("corrupt.png"));
}

TEST_F(MapServerMap, SaveWritesMapSaverStyleAndLoadsBack) {
  OccupancyGrid grid;
  grid.width = 4;
  grid.height = 3;
  grid.resolution_m = 0.0505;
  grid.origin = Pose2(-1.25, 3.0, 0.25);
  grid.cells = {0, 100, -1, 10, 70, 0, 0, 0, 30, -1, 100, 0};
  const fs::path yaml = dir_ / "saved.yaml";
  ASSERT_TRUE(save_map_server_map(yaml, grid).ok());
  ASSERT_TRUE(fs::exists(dir_ / "saved.pgm"));
  auto image = read_pgm(dir_ / "saved.pgm");
  ASSERT_TRUE(image.ok());
  // The image's top row is the grid's row 2: {30 -> unknown, -1, 100, 0}.
  EXPECT_EQ(image->pixels[0], 205);
  EXPECT_EQ(image->pixels[2], 0);
  EXPECT_EQ(image->pixels[3], 254);
  auto loaded = load_map_server_map(yaml);
  ASSERT_TRUE(loaded.ok()) << loaded.error();
  EXPECT_EQ(loaded->width, 4);
  EXPECT_EQ(loaded->height, 3);
  EXPECT_DOUBLE_EQ(loaded->resolution_m, 0.0505);
  EXPECT_EQ(loaded->origin, grid.origin);
  const std::vector<int8_t> trinary = {0, 100, -1, 0, 100, 0, 0, 0, -1, -1, 100, 0};
  EXPECT_EQ(loaded->cells, trinary);
}

TEST_F(MapServerMap, ReadsTheIntelDataset) {
  PSOLOC_REQUIRE_SHARED_FILE("data/maps/intel.yaml");
  auto grid = load_map_server_map(::psoloc::testing::shared_file("data/maps/intel.yaml"));
  ASSERT_TRUE(grid.ok()) << grid.error();
  EXPECT_EQ(grid->width, 888);
  EXPECT_EQ(grid->height, 848);
  EXPECT_DOUBLE_EQ(grid->resolution_m, 0.0505);
  EXPECT_DOUBLE_EQ(grid->origin.x, -0.02525);
  size_t occupied = 0;
  size_t free = 0;
  for (int8_t c : grid->cells) {
    occupied += c == OccupancyGrid::kOccupied;
    free += c == OccupancyGrid::kFree;
  }
  EXPECT_GT(occupied, 1000u);
  EXPECT_GT(free, occupied);
  EXPECT_TRUE(validate(*grid).ok());
}

}  // namespace
}  // namespace psoloc

namespace psoloc {
namespace {

TEST(MapServerYaml, UnknownKeysAreWarnedNamingTheKeyWithACloseMatch) {
  Result<MapServerMetadata> meta = parse_map_server_yaml(
      "image: m.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nnegat: 1\ncolour: red\n", "map.yaml", ".");
  ASSERT_TRUE(meta.ok()) << meta.error();
  ASSERT_EQ(meta->warnings.size(), 2u);
  EXPECT_THAT(meta->warnings[0], ::testing::StartsWith("map.yaml: negat: unknown map_server key"));
  EXPECT_THAT(meta->warnings[0], ::testing::HasSubstr("did you mean negate?"));
  EXPECT_THAT(meta->warnings[1], ::testing::StartsWith("map.yaml: colour: unknown map_server key"));
  EXPECT_FALSE(meta->negate);  // the typo changed nothing: that is why it is reported

  Result<MapServerMetadata> clean = parse_map_server_yaml(
      "image: m.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\n"
      "free_thresh: 0.196\nmode: trinary\n",
      "map.yaml", ".");
  ASSERT_TRUE(clean.ok()) << clean.error();
  EXPECT_TRUE(clean->warnings.empty());
}

}  // namespace
}  // namespace psoloc
