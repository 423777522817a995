// Text boxes: read back from an SVG (anchor, size, rotation), overlap detection,
// and SvgCanvas::label placing a label where no other text is.

#include "tools/psoloc/render/text_box.h"

#include <gtest/gtest.h>

#include <string>

#include "tools/psoloc/render/svg_canvas.h"

namespace psoloc {
namespace {

TEST(TextBox, ReadsAnchorSizeAndRotationFromSvg) {
  const std::string svg =
      "<svg><text x=\"100\" y=\"50\" font-size=\"10\" text-anchor=\"middle\">abcd</text>"
      "<text x=\"10\" y=\"200\" font-size=\"12\" text-anchor=\"middle\" "
      "transform=\"rotate(-90.00 10 200)\">y [m]</text>"
      "<text x=\"0\" y=\"20\" font-size=\"10\">a &amp; b</text></svg>";
  const std::vector<TextBox> boxes = svg_text_boxes(svg);
  ASSERT_EQ(boxes.size(), 3u);
  // 4 characters at 10 px: 24 px wide, centred on x = 100.
  EXPECT_NEAR(boxes[0].x0, 88.0, 1e-9);
  EXPECT_NEAR(boxes[0].x1, 112.0, 1e-9);
  EXPECT_LT(boxes[0].y0, 50.0);
  EXPECT_GT(boxes[0].y1, 50.0);
  // Rotated: tall and narrow, centred on y = 200.
  EXPECT_GT(boxes[1].y1 - boxes[1].y0, boxes[1].x1 - boxes[1].x0);
  EXPECT_NEAR((boxes[1].y0 + boxes[1].y1) / 2.0, 200.0, 1e-9);
  // "a & b" is five characters once unescaped.
  EXPECT_EQ(boxes[2].text, "a & b");
  EXPECT_NEAR(boxes[2].x1 - boxes[2].x0, 30.0, 1e-9);
}

TEST(TextBox, FindsTheOverlappingPair) {
  const std::vector<TextBox> apart = {text_box(0, 20, "truth", 12, 0, 0),
                                      text_box(0, 60, "estimate", 12, 0, 0)};
  EXPECT_FALSE(first_overlap(apart).has_value());
  // The old render defect: "truth" and "estimate" drawn a few pixels apart.
  const std::vector<TextBox> clash = {text_box(0, 20, "truth", 12, 0, 0),
                                      text_box(8, 24, "estimate", 12, 0, 0)};
  ASSERT_TRUE(first_overlap(clash).has_value());
  EXPECT_EQ(first_overlap(clash)->first.text, "truth");
}

TEST(SvgCanvas, LabelsAtOnePointNeverOverlap) {
  SvgCanvas canvas({0.0, 0.0}, {4.0, 3.0}, 100.0, 20.0);
  // Eight labels for the same point: each goes where nothing is, or is left out.
  int placed = 0;
  for (int i = 0; i < 8; ++i) {
    if (canvas.label({2.0, 1.5}, "label " + std::to_string(i), 12.0, "#000000")) ++placed;
  }
  EXPECT_GE(placed, 4);
  const auto overlap = first_overlap(svg_text_boxes(canvas.str()));
  EXPECT_FALSE(overlap.has_value()) << overlap->first.text << " / " << overlap->second.text;
  // And the canvas's own record matches what the SVG says.
  EXPECT_EQ(canvas.text_boxes().size(), static_cast<size_t>(placed));
}

TEST(SvgCanvas, LabelStaysInsideThePlotArea) {
  SvgCanvas canvas({0.0, 0.0}, {1.0, 1.0}, 100.0, 20.0);
  ASSERT_TRUE(canvas.label({0.99, 0.99}, "corner", 12.0, "#000000"));
  const TextBox box = canvas.text_boxes().front();
  EXPECT_GE(box.x0, canvas.plot_left_px());
  EXPECT_LE(box.x1, canvas.plot_right_px());
  EXPECT_GE(box.y0, canvas.plot_top_px());
  EXPECT_LE(box.y1, canvas.plot_bottom_px());
}

}  // namespace
}  // namespace psoloc
