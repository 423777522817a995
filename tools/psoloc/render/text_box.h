#pragma once

// TextBox: where a text element of a figure lies, in pixels, estimated from its
// anchor, font size and length (the generic sans-serif fonts of plot_style.h are
// at most about 0.6 em wide per character on average). Used to place labels and,
// in the tests, to prove that no two texts of a figure overlap.

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace psoloc {

struct TextBox {
  double x0 = 0.0;  // left
  double y0 = 0.0;  // top
  double x1 = 0.0;  // right
  double y1 = 0.0;  // bottom
  std::string text;

  bool overlaps(const TextBox& other) const {
    return x0 < other.x1 && other.x0 < x1 && y0 < other.y1 && other.y0 < y1;
  }
};

// Estimated advance width of `text` (UTF-8) at `size_px`.
double text_width_px(const std::string& text, double size_px);

// The box of a text at (x, y) (SVG baseline point), anchored at its start, middle
// or end (0, 1, 2), turned by rotate_deg about (x, y) (multiples of 90 only).
TextBox text_box(double x_px, double y_px, const std::string& text, double size_px, int anchor,
                 double rotate_deg);

// Every <text> element of an SVG document as a box: reads x, y, font-size,
// text-anchor and a rotate(...) transform, and the element's (unescaped) text.
std::vector<TextBox> svg_text_boxes(const std::string& svg);

// The first pair of boxes that overlap, if any.
std::optional<std::pair<TextBox, TextBox>> first_overlap(const std::vector<TextBox>& boxes);

}  // namespace psoloc
