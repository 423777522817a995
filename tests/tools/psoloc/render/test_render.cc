// SVG rendering: well-formed documents with the expected elements for a wall map,
// an occupancy grid and a line plot; base64; reading estimates back from files.

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/sim/bundled_workspace.h"
#include "tools/psoloc/render/estimate_files.h"
#include "tools/psoloc/render/line_plot.h"
#include "tools/psoloc/render/scene.h"
#include "tools/psoloc/render/svg_canvas.h"
#include "tools/psoloc/render/text_box.h"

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
  scene.robots = {{bundled_trap_pose(), kTruthColor, "P1", "truth"},
                  {bundled_trap_twin_pose(), kEstimateColor, "", "estimate", kEstimateDash}};
  scene.scan_points = {{1.0, 1.0}, {2.0, 1.5}};
  scene.swarm = {Pose2(1, 1, 0), Pose2(2, 2, 1), Pose2(3, 1, 2)};
  const Result<std::string> svg = render_scene_svg(scene);
  ASSERT_TRUE(svg.ok()) << svg.error();
  EXPECT_EQ(svg->rfind("<?xml", 0), 0u);
  EXPECT_TRUE(tags_balanced(*svg));
  const WallMap map = bundled_workspace();
  // One black 2 px line per wall, and one more: the legend's "map walls".
  EXPECT_EQ(count(*svg, "stroke=\"#000000\" stroke-width=\"2.00\" stroke-linecap"),
            map.walls().size() + 1);
  EXPECT_EQ(count(*svg, "class=\"diamond\""), map.corners().size());
  EXPECT_EQ(count(*svg, std::string("fill=\"") + kSwarmColor + "\" fill-opacity=\"0.70\""), 3u);
  EXPECT_NE(svg->find(kTruthColor), std::string::npos);
  EXPECT_NE(svg->find(kEstimateColor), std::string::npos);
  EXPECT_NE(svg->find("walls &amp; &lt;corners&gt;"), std::string::npos);
  EXPECT_NE(svg->find(">P1</text>"), std::string::npos);
}

// The issue-14 defects of the old figures: no axes, no legend, no scale, labels
// drawn on top of each other.
TEST(RenderScene, HasMetricAxesLegendScaleBarAndNoOverlappingText) {
  Scene scene;
  scene.map = bundled_workspace();
  scene.title = "two robots at one place";
  // Truth and estimate 1 cm apart, both labelled: the labels must not collide.
  scene.robots = {{bundled_trap_pose(), kTruthColor, "truth", "true pose"},
                  {bundled_trap_pose() * Pose2(0.01, 0.0, 0.0), kEstimateColor, "estimate",
                   "estimate", kEstimateDash}};
  scene.notes = {"error 1.0 cm"};
  const Result<std::string> svg = render_scene_svg(scene);
  ASSERT_TRUE(svg.ok()) << svg.error();
  EXPECT_NE(svg->find(">x [m]</text>"), std::string::npos);
  EXPECT_NE(svg->find(">y [m]</text>"), std::string::npos);
  EXPECT_NE(svg->find("class=\"axes\""), std::string::npos);
  EXPECT_NE(svg->find("class=\"legend\""), std::string::npos);
  EXPECT_NE(svg->find("class=\"scale-bar\""), std::string::npos);
  EXPECT_NE(svg->find(">true pose</text>"), std::string::npos);
  EXPECT_NE(svg->find(" m</text>"), std::string::npos);  // the scale bar's length
  EXPECT_EQ(svg->find("font-family=\"sans-serif\""), std::string::npos);
  EXPECT_NE(svg->find(kFontFamily), std::string::npos);
  const auto overlap = first_overlap(svg_text_boxes(*svg));
  EXPECT_FALSE(overlap.has_value())
      << "'" << overlap->first.text << "' overlaps '" << overlap->second.text << "'";
}

TEST(RenderScene, FootprintIsTheRobotRadius) {
  Scene scene;
  scene.map = bundled_workspace();
  scene.pixels_per_m = 100.0;
  scene.robot_radius_m = 0.25;
  scene.robots = {{Pose2(1.0, 1.0, 0.0), kTruthColor, "", "truth"}};
  const Result<std::string> svg = render_scene_svg(scene);
  ASSERT_TRUE(svg.ok()) << svg.error();
  // The footprint polygon: its points span 2 * 0.25 m = 50 px across.
  const size_t at = svg->find("<polygon points=");
  ASSERT_NE(at, std::string::npos);
  const size_t begin = svg->find('"', at) + 1;
  std::stringstream points(svg->substr(begin, svg->find('"', begin) - begin));
  double min_x = 1e9, max_x = -1e9;
  for (std::string pair; points >> pair;) {
    const double x = std::stod(pair.substr(0, pair.find(',')));
    min_x = std::min(min_x, x);
    max_x = std::max(max_x, x);
  }
  EXPECT_NEAR(max_x - min_x, 50.0, 0.5);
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
  // Bounds x -1..0, y 0..2 padded by 0.1 m (one cell), the plot area from (62, 14):
  // the origin is at pixel (172, 224); the unrotated 200 x 100 px image hangs up
  // from it, turned -90 deg in SVG's y-down frame.
  EXPECT_NE(svg->find("<image x=\"172.00\" y=\"124.00\" width=\"200.00\" height=\"100.00\" "
                      "transform=\"rotate(-90.00 172.00 224.00)\""),
            std::string::npos)
      << svg->substr(0, 600);
  // Crisp cells: nearest-neighbour for browsers and for librsvg.
  EXPECT_NE(svg->find("image-rendering:pixelated"), std::string::npos);
  EXPECT_NE(svg->find("image-rendering=\"optimizeSpeed\""), std::string::npos);
  grid.origin.theta = 0.0;
  scene.map = grid;
  const Result<std::string> flat = render_scene_svg(scene);
  ASSERT_TRUE(flat.ok()) << flat.error();
  const size_t image = flat->find("<image");
  ASSERT_NE(image, std::string::npos);
  EXPECT_EQ(flat->substr(image, flat->find("href=", image) - image).find("transform="),
            std::string::npos);
}

TEST(RenderLinePlot, OnePolylinePerSeriesPieceWithAxisTitlesAndRoundLogTicks) {
  LinePlot plot;
  plot.title = "fitness";
  plot.x_label = "iteration";
  plot.y_label = "best fitness [m]";
  plot.log_y = true;
  plot.series = {{"a", "", {1.0, 0.5, 0.1}}, {"b", "", {2.0, 0.0, 0.2, 0.3}}};
  const std::string svg = render_line_plot_svg(plot);
  EXPECT_TRUE(tags_balanced(svg));
  // a: one piece; b: 2.0 alone (a marker: its 0.0 cannot be drawn on a log axis),
  // then 0.2-0.3.
  EXPECT_EQ(count(svg, "<polyline"), 2u);
  EXPECT_EQ(svg.find("nan"), std::string::npos);
  EXPECT_NE(svg.find(">iteration</text>"), std::string::npos);
  EXPECT_NE(svg.find(">best fitness [m]</text>"), std::string::npos);
  // Log ticks at round values: 0.1 and 1 are on the axis, 0.3 (a data value) is not.
  EXPECT_NE(svg.find(">0.1</text>"), std::string::npos);
  EXPECT_NE(svg.find(">1</text>"), std::string::npos);
  EXPECT_EQ(svg.find(">0.3</text>"), std::string::npos);
  // The two series differ in dash as well as in colour (greyscale-safe).
  EXPECT_NE(svg.find("stroke-dasharray"), std::string::npos);
  EXPECT_NE(svg.find("class=\"legend\""), std::string::npos);
  const auto overlap = first_overlap(svg_text_boxes(svg));
  EXPECT_FALSE(overlap.has_value()) << overlap->first.text << " / " << overlap->second.text;
}

TEST(RenderLinePlot, TimeAxisMarkersBandAndLowerPanelShareOneXAxis) {
  LinePlot plot;
  plot.title = "error over time";
  plot.x_label = "time [s]";
  plot.y_label = "error [m]";
  PlotSeries dots{"error", "", {0.1, 0.2, std::nan(""), 0.4}};
  dots.x = {10.0, 20.0, 30.0, 47.0};
  dots.draw = SeriesDraw::kMarkers;
  plot.series = {dots};
  PlotBand band;
  band.label = "status";
  band.categories = {{"LOCALIZED", kOkabeGreen}, {"AMBIGUOUS", kOkabeOrange}};
  band.category = {1, 1, 0, 0};
  band.x = dots.x;
  plot.bands = {band};
  PlotPanel panel;
  panel.y_label = "hypotheses [count]";
  PlotSeries steps{"count", "", {2.0, 2.0, 1.0, 1.0}};
  steps.x = dots.x;
  steps.draw = SeriesDraw::kSteps;
  panel.series = {steps};
  plot.panels = {panel};
  const std::string svg = render_line_plot_svg(plot);
  EXPECT_TRUE(tags_balanced(svg));
  // Three markers (the NaN is a gap), in the legend as a marker.
  EXPECT_EQ(count(svg, "class=\"marker\""), 3u + 1u);
  // x runs over round seconds from 10 to 50, not over indices.
  EXPECT_NE(svg.find(">50</text>"), std::string::npos);
  EXPECT_NE(svg.find(">10</text>"), std::string::npos);
  // The band: one rectangle per run of a status, plus its frame; swatches in the legend.
  const size_t band_at = svg.find("<g class=\"band\">");
  ASSERT_NE(band_at, std::string::npos);
  EXPECT_EQ(count(svg.substr(band_at, svg.find("</g>", band_at) - band_at), "<rect"), 3u);
  EXPECT_NE(svg.find(">AMBIGUOUS</text>"), std::string::npos);
  EXPECT_NE(svg.find(">status</text>"), std::string::npos);
  // The lower panel's title and its step line.
  EXPECT_NE(svg.find(">hypotheses [count]</text>"), std::string::npos);
  EXPECT_EQ(count(svg, "<polyline"), 1u);
  const auto overlap = first_overlap(svg_text_boxes(svg));
  EXPECT_FALSE(overlap.has_value()) << overlap->first.text << " / " << overlap->second.text;
}

TEST(RenderScene, PositionEllipseFollowsTheCovariance) {
  Eigen::Matrix2d covariance;
  covariance << 4.0, 0.0, 0.0, 1.0;  // sigma 2 m along x, 1 m along y
  SceneEllipse e = position_ellipse({1.0, 2.0}, covariance, 2.0);
  EXPECT_NEAR(e.a_m, 4.0, 1e-9);
  EXPECT_NEAR(e.b_m, 2.0, 1e-9);
  EXPECT_NEAR(std::abs(std::sin(e.angle_rad)), 0.0, 1e-9);
  // Correlated x and y: the major axis on the diagonal.
  covariance << 1.0, 0.9, 0.9, 1.0;
  e = position_ellipse({0.0, 0.0}, covariance, 1.0);
  EXPECT_NEAR(e.a_m, std::sqrt(1.9), 1e-9);
  EXPECT_NEAR(e.b_m, std::sqrt(0.1), 1e-9);
  EXPECT_NEAR(std::abs(std::tan(e.angle_rad)), 1.0, 1e-9);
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

TEST(EstimateFiles, ReadsReportRowsAndNamesTheLineOfABadOne) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("psoloc-render-test-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "r.csv") << "scan,timestamp,status,has_pose,x,y,theta\n"
                                  "0,1.0,NEED_MORE_DATA,0,0,0,0\n"
                                  "1,2.0,LOCALIZED,1,3.5,4.5,0.25\n";
  const auto rows = read_report_rows(dir / "r.csv");
  ASSERT_TRUE(rows.ok()) << rows.error();
  ASSERT_EQ(rows->size(), 2U);
  EXPECT_FALSE((*rows)[0].has_pose);
  EXPECT_EQ((*rows)[1].status, "LOCALIZED");
  EXPECT_NEAR((*rows)[1].pose.y, 4.5, 1e-12);
  EXPECT_FALSE((*rows)[1].sigma.has_value());  // no sigma columns in this report
  std::ofstream(dir / "bad.csv") << "scan,timestamp,status,has_pose,x,y,theta\n"
                                    "0,1.0,LOCALIZED,1,north,0,0\n";
  const auto bad = read_report_rows(dir / "bad.csv");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().find("bad.csv:2: not a number"), std::string::npos) << bad.error();
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace psoloc
