// SvgCanvas::polyline: one element for the whole path, vertices closer than the
// minimum step to the last drawn one skipped, the end point always kept.

#include "tools/psoloc/render/svg_canvas.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace psoloc {
namespace {

size_t count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(SvgCanvas, PolylineSkipsSubPixelStepsAndKeepsTheEnd) {
  SvgCanvas canvas({0.0, 0.0}, {10.0, 10.0}, 10.0, 0.0);  // 10 px per m, no margin
  std::vector<Eigen::Vector2d> points;
  for (int i = 0; i <= 1000; ++i) points.emplace_back(0.01 * i, 5.0);  // 0.1 px steps
  canvas.polyline(points, "#ff0000", 1.5);
  const std::string svg = canvas.str();
  ASSERT_EQ(count(svg, "<polyline"), 1u) << svg;
  const size_t begin = svg.find("points=\"") + 8;
  const std::string list = svg.substr(begin, svg.find('"', begin) - begin);
  // 100 px of path at a 1 px minimum step: at most 101 of the 1001 vertices, each
  // at least 1 px from the one before (but the last), and the last at x = 100 px.
  const size_t vertices = count(list, ",");
  EXPECT_LE(vertices, 101u) << list;
  EXPECT_GE(vertices, 90u) << list;
  std::vector<double> xs;
  for (size_t at = 0; at < list.size();) {
    xs.push_back(std::stod(list.substr(at)));
    at = list.find(' ', at);
    if (at == std::string::npos) break;
    ++at;
  }
  ASSERT_EQ(xs.size(), vertices);
  for (size_t i = 1; i + 1 < xs.size(); ++i) EXPECT_GE(xs[i] - xs[i - 1], 0.99) << "vertex " << i;
  EXPECT_NE(list.find("100.00,50.00"), std::string::npos) << list;
  EXPECT_EQ(list.rfind("0.00,50.00", 0), 0u) << list;
}

TEST(SvgCanvas, PolylineNeedsTwoPoints) {
  SvgCanvas canvas({0.0, 0.0}, {1.0, 1.0}, 10.0);
  canvas.polyline({{0.5, 0.5}}, "#000000", 1.0);
  EXPECT_EQ(canvas.str().find("<polyline"), std::string::npos);
}

}  // namespace
}  // namespace psoloc
