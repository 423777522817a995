// PNG output: the rasterized SVG decodes with the project's PNG reader, has the
// SVG's size, shows the drawing (not blank), places a yawed grid where its origin
// says, and `psoloc render --png` writes such a file. Without librsvg in the build
// the call must fail and say which packages to install.

#include <gtest/gtest.h>
#include <unistd.h>
#include <CLI/CLI.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/io/map_file.h"
#include "core/io/png_image.h"
#include "core/sim/bundled_workspace.h"
#include "tools/psoloc/commands/commands.h"
#include "tools/psoloc/render/png_export.h"
#include "tools/psoloc/render/scene.h"

namespace psoloc {
namespace {

// The `width="..."` attribute of the root <svg> element, px.
double svg_attribute(const std::string& svg, const std::string& name) {
  const size_t root = svg.find("<svg");
  const size_t at = svg.find(" " + name + "=\"", root);
  return std::stod(svg.substr(at + name.size() + 3));
}

bool is_dark(const Image8& image, int col, int row) {
  const uint8_t* p = image.pixel(col, row);
  int sum = 0;
  for (int c = 0; c < std::min(3, image.channels); ++c) sum += p[c];
  return sum < 60 * std::min(3, image.channels);
}

struct Box {
  int min_col = 1 << 30, max_col = -1, min_row = 1 << 30, max_row = -1;
  int count = 0;
};

// Dark pixels inside [col0, col1) x [row0, row1) (default: the whole image).
Box dark_box(const Image8& image, int col0 = 0, int row0 = 0, int col1 = -1, int row1 = -1) {
  Box box;
  if (col1 < 0) col1 = image.width;
  if (row1 < 0) row1 = image.height;
  for (int row = row0; row < row1; ++row) {
    for (int col = col0; col < col1; ++col) {
      if (!is_dark(image, col, row)) continue;
      box.min_col = std::min(box.min_col, col);
      box.max_col = std::max(box.max_col, col);
      box.min_row = std::min(box.min_row, row);
      box.max_row = std::max(box.max_row, row);
      ++box.count;
    }
  }
  return box;
}

TEST(PngExport, WallSceneDecodesAtTheSvgSizeAndIsNotBlank) {
  if (!png_export_available()) GTEST_SKIP() << "built without librsvg/cairo";
  Scene scene;
  scene.map = bundled_workspace();
  scene.robots = {{bundled_trap_pose(), kTruthColor, "P1"}};
  const Result<std::string> svg = render_scene_svg(scene);
  ASSERT_TRUE(svg.ok()) << svg.error();
  const Result<std::string> png = svg_to_png(*svg);
  ASSERT_TRUE(png.ok()) << png.error();
  const Result<Image8> image = parse_png(*png, "scene.png");
  ASSERT_TRUE(image.ok()) << image.error();
  EXPECT_EQ(image->width, static_cast<int>(std::ceil(svg_attribute(*svg, "width"))));
  EXPECT_EQ(image->height, static_cast<int>(std::ceil(svg_attribute(*svg, "height"))));
  // The walls are black 2 px lines around most of the picture; the truth is blue.
  const Box walls = dark_box(*image);
  EXPECT_GT(walls.count, 1000);
  EXPECT_GT(walls.max_col - walls.min_col, image->width / 2);
  int blue = 0;
  for (int row = 0; row < image->height; ++row) {
    for (int col = 0; col < image->width; ++col) {
      const uint8_t* p = image->pixel(col, row);
      if (image->channels >= 3 && p[2] > p[0] + 40 && p[2] > p[1] + 40) ++blue;
    }
  }
  EXPECT_GT(blue, 20);

  const Result<std::string> doubled = svg_to_png(*svg, 2.0);
  ASSERT_TRUE(doubled.ok()) << doubled.error();
  const Result<Image8> big = parse_png(*doubled, "scene2.png");
  ASSERT_TRUE(big.ok()) << big.error();
  EXPECT_NEAR(big->width, 2 * image->width, 1);
}

// A 2 x 1 m grid whose bottom row is a wall, origin (0, 0) turned by +90 deg: the
// wall must be a vertical strip along x = -0.1..0, y = 0..2 (drawn unrotated it
// would be a horizontal one).
TEST(PngExport, YawedGridIsDrawnRotatedAboutItsOrigin) {
  if (!png_export_available()) GTEST_SKIP() << "built without librsvg/cairo";
  OccupancyGrid grid;
  grid.width = 20;
  grid.height = 10;
  grid.resolution_m = 0.1;
  grid.origin = Pose2(0.0, 0.0, kPi / 2.0);
  grid.cells.assign(200, OccupancyGrid::kFree);
  for (int col = 0; col < 20; ++col)
    grid.cells[static_cast<size_t>(col)] = OccupancyGrid::kOccupied;
  Scene scene;
  scene.map = grid;
  scene.pixels_per_m = 100.0;
  const Result<std::string> svg = render_scene_svg(scene);
  ASSERT_TRUE(svg.ok()) << svg.error();
  const Result<std::string> png = svg_to_png(*svg);
  ASSERT_TRUE(png.ok()) << png.error();
  const Result<Image8> image = parse_png(*png, "grid.png");
  ASSERT_TRUE(image.ok()) << image.error();
  // Bounds x -1..0, y 0..2, padded by 0.1 m (one cell), 100 px/m, the plot area's
  // top-left corner at (62, 14) (the axes' left margin, no title): world x maps to
  // column 62 + (x + 1.1) * 100, world y to row 14 + (2.1 - y) * 100. The cells are
  // whole 10 px squares drawn nearest-neighbour, so the wall's edges are crisp: one
  // pixel of tolerance. Only the plot area is searched (the frame is dark too).
  const Box wall = dark_box(*image, 64, 16, 62 + 120 - 2, 14 + 220 - 2);
  ASSERT_GT(wall.count, 0);
  EXPECT_NEAR(wall.min_col, 62 + 100, 1);      // x = -0.1
  EXPECT_NEAR(wall.max_col, 62 + 110 - 1, 1);  // x = 0
  EXPECT_NEAR(wall.min_row, 14 + 10, 1);       // y = 2
  EXPECT_NEAR(wall.max_row, 14 + 210 - 1, 1);  // y = 0
}

TEST(PngExport, BadInputFailsWithAReason) {
  if (!png_export_available()) GTEST_SKIP() << "built without librsvg/cairo";
  const std::string tiny =
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"10\" height=\"10\"></svg>";
  const Result<std::string> zero = svg_to_png(tiny, 0.0);
  ASSERT_FALSE(zero.ok());
  EXPECT_NE(zero.error().find("scale"), std::string::npos) << zero.error();
  EXPECT_FALSE(svg_to_png("not an svg <<<").ok());
  const Result<std::string> huge = svg_to_png(tiny, 1e6);
  ASSERT_FALSE(huge.ok());
  EXPECT_NE(huge.error().find("16384"), std::string::npos) << huge.error();
}

TEST(PngExport, UnavailableBuildSaysWhichPackagesToInstall) {
  if (png_export_available()) GTEST_SKIP() << "built with librsvg/cairo";
  const Result<std::string> png = svg_to_png("<svg/>");
  ASSERT_FALSE(png.ok());
  EXPECT_NE(png.error().find("librsvg2-dev"), std::string::npos) << png.error();
}

TEST(RenderCommand, PngFlagWritesADecodablePng) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("psoloc_render_png_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  ASSERT_TRUE(save_map(dir / "walls.yaml", Map(bundled_workspace())).ok());
  const std::string out = (dir / "walls.png").string();
  const std::string map = (dir / "walls.yaml").string();
  CLI::App app{"psoloc"};
  add_render_command(app);
  std::vector<const char*> argv{"psoloc", "render", "--map",    map.c_str(),
                                "--png",  "--out",  out.c_str()};
  if (!png_export_available()) {
    EXPECT_ANY_THROW(app.parse(static_cast<int>(argv.size()), argv.data()));
    EXPECT_FALSE(std::filesystem::exists(out));
  } else {
    app.parse(static_cast<int>(argv.size()), argv.data());
    const Result<Image8> image = read_png(out);
    ASSERT_TRUE(image.ok()) << image.error();
    EXPECT_GT(dark_box(*image).count, 1000);
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace psoloc
