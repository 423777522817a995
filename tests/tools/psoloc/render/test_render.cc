// SVG rendering: well-formed documents with the expected elements for a wall map,
// an occupancy grid and a line plot; base64; reading estimates back from files.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/sim/bundled_workspace.h"
#include "tools/psoloc/render/estimate_files.h"
#include "tools/psoloc/render/line_plot.h"
#include "tools/psoloc/render/scene.h"
#include "tools/psoloc/render/svg_canvas.h"

namespace psoloc {
namespace {

// True when every opening tag is closed in order (self-closing tags count as both).
bool tags_balanced(const std::string& svg) {
  std::vector<std::string> open;
  size_t i = 0;
  while ((i = svg.find('<', i)) != std::string::npos) {
    const size_t end = svg.find('>', i);
    if (end == std::string::npos) return false;
    const std::string tag = svg.substr(i + 1, end - i - 1);
    i = end + 1;
    if (tag.empty() || tag[0] == '?' || tag[0] == '!') continue;
    if (tag.back() == '/') continue;
    const size_t name_end = tag.find_first_of(" \t\n");
    if (tag[0] == '/') {
      if (open.empty() || open.back() != tag.substr(1)) return false;
      open.pop_back();
    } else {
      open.push_back(tag.substr(0, name_end));
    }
  }
  return open.empty();
}

size_t count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t i = text.find(what); i != std::string::npos; i = text.find(what, i + 1)) ++n;
  return n;
}

TEST(RenderScene, WallMapHasWallsCornersRobotsAndPoints) {
  Scene scene;
  scene.map = bundled_workspace();
  scene.title = "walls & <corners>";
  scene.robots = {{bundled_trap_pose(), kTruthColor, "P1"},
                  {bundled_trap_twin_pose(), kEstimateColor, ""}};
  scene.scan_points = {{1.0, 1.0}, {2.0, 1.5}};
  scene.swarm = {Pose2(1, 1, 0), Pose2(2, 2, 1), Pose2(3, 1, 2)};
  const Result<std::string> svg = render_scene_svg(scene);
  ASSERT_TRUE(svg.ok()) << svg.error();
  EXPECT_EQ(svg->rfind("<?xml", 0), 0u);
  EXPECT_TRUE(tags_balanced(*svg));
  const WallMap map = bundled_workspace();
  EXPECT_EQ(count(*svg, "stroke=\"black\" stroke-width=\"2.00\""), map.walls().size());
  // Corners (red) and scan points (green) are diamonds.
  EXPECT_EQ(count(*svg, "class=\"diamond\""), map.corners().size() + 2);
  EXPECT_EQ(count(*svg, "<circle"), 3u);
  EXPECT_NE(svg->find(kTruthColor), std::string::npos);
  EXPECT_NE(svg->find(kEstimateColor), std::string::npos);
  EXPECT_NE(svg->find("walls &amp; &lt;corners&gt;"), std::string::npos);
}

TEST(RenderScene, OccupancyGridIsAnEmbeddedPng) {
  OccupancyGrid grid;
  grid.width = 20;
  grid.height = 10;
  grid.resolution_m = 0.1;
  grid.cells.assign(200, OccupancyGrid::kFree);
  for (int col = 0; col < 20; ++col)
    grid.cells[static_cast<size_t>(col)] = OccupancyGrid::kOccupied;
  grid.cells[150] = OccupancyGrid::kUnknown;
  Scene scene;
  scene.map = grid;
  scene.robots = {{Pose2(1.0, 0.5, 0.3), kTruthColor, ""}};
  const Result<std::string> svg = render_scene_svg(scene);
  ASSERT_TRUE(svg.ok()) << svg.error();
  EXPECT_TRUE(tags_balanced(*svg));
  EXPECT_NE(svg->find("<image"), std::string::npos);
  EXPECT_NE(svg->find("data:image/png;base64,iVBORw0KGgo"), std::string::npos);  // PNG magic
  EXPECT_EQ(count(*svg, "class=\"diamond\""), 0u);
}

TEST(RenderScene, YawedGridImageIsRotatedAboutItsOrigin) {
  OccupancyGrid grid;
  grid.width = 20;
  grid.height = 10;
  grid.resolution_m = 0.1;
  grid.origin = Pose2(0.0, 0.0, kPi / 2.0);
  grid.cells.assign(200, OccupancyGrid::kFree);
  Scene scene;
  scene.map = grid;
  scene.pixels_per_m = 100.0;
  const Result<std::string> svg = render_scene_svg(scene);
  ASSERT_TRUE(svg.ok()) << svg.error();
  // Bounds x -1..0, y 0..2 padded by 0.1 m, 10 px margin: the origin is at pixel
  // (120, 220); the unrotated 200 x 100 px image hangs up from it, turned -90 deg
  // in SVG's y-down frame.
  EXPECT_NE(svg->find("<image x=\"120.00\" y=\"120.00\" width=\"200.00\" height=\"100.00\" "
                      "transform=\"rotate(-90.00 120.00 220.00)\""),
            std::string::npos)
      << svg->substr(0, 600);
  grid.origin.theta = 0.0;
  scene.map = grid;
  const Result<std::string> flat = render_scene_svg(scene);
  ASSERT_TRUE(flat.ok()) << flat.error();
  EXPECT_EQ(flat->find("transform="), std::string::npos);
}

TEST(RenderLinePlot, OnePolylinePerSeries) {
  LinePlot plot;
  plot.title = "fitness";
  plot.log_y = true;
  plot.series = {{"a", "red", {1.0, 0.5, 0.1}}, {"b", "green", {2.0, 0.0, 0.2}}};
  const std::string svg = render_line_plot_svg(plot);
  EXPECT_TRUE(tags_balanced(svg));
  EXPECT_EQ(count(svg, "<polyline"), 2u);
  // The 0.0 of series b cannot be drawn on a log axis and is skipped.
  EXPECT_EQ(svg.find("nan"), std::string::npos);
}

TEST(SvgCanvas, FlipsYAndEncodesBase64) {
  SvgCanvas canvas({0.0, 0.0}, {2.0, 1.0}, 100.0, 10.0);
  EXPECT_DOUBLE_EQ(canvas.width_px(), 220.0);
  EXPECT_DOUBLE_EQ(canvas.to_px({0.0, 1.0}).y(), 10.0);
  EXPECT_DOUBLE_EQ(canvas.to_px({0.0, 0.0}).y(), 110.0);
  const std::vector<uint8_t> man = {'M', 'a', 'n'};
  EXPECT_EQ(base64_encode(man), "TWFu");
  EXPECT_EQ(base64_encode(std::span<const uint8_t>(man.data(), 2)), "TWE=");
  EXPECT_EQ(base64_encode(std::span<const uint8_t>(man.data(), 1)), "TQ==");
}

TEST(EstimateFiles, ReadTumByTimestampAndReportByScan) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("psoloc-render-test-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "t.tum") << "1.000000 1.0 2.0 0 0 0 0 1\n"
                                  "2.000000 3.0 4.0 0 0 0 0.7071067811865476 "
                                  "0.7071067811865476\n";
  std::ofstream(dir / "r.csv") << "scan,timestamp,status,has_pose,x,y,theta\n"
                                  "0,1.0,NEED_MORE_DATA,0,0,0,0\n"
                                  "1,2.0,LOCALIZED,1,3.5,4.5,0.25\n";
  const auto tum = find_tum_pose(dir / "t.tum", 2.0);
  ASSERT_TRUE(tum.ok()) << tum.error();
  ASSERT_TRUE(tum->has_value());
  EXPECT_NEAR((*tum)->x, 3.0, 1e-12);
  EXPECT_NEAR((*tum)->theta, kPi / 2.0, 1e-9);
  EXPECT_FALSE(find_tum_pose(dir / "t.tum", 5.0)->has_value());
  const auto row = find_report_pose(dir / "r.csv", 1);
  ASSERT_TRUE(row.ok()) << row.error();
  ASSERT_TRUE(row->has_value());
  EXPECT_NEAR((*row)->y, 4.5, 1e-12);
  EXPECT_FALSE(find_report_pose(dir / "r.csv", 0)->has_value());
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace psoloc
