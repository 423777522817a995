#include "tools/psoloc/render/legend.h"

#include <algorithm>

namespace psoloc {

namespace {

constexpr double kSymbolPx = 26.0;
constexpr double kPadPx = 6.0;

double row_px(double font_px) { return 1.5 * font_px; }

}  // namespace

std::vector<LegendEntry> unique_entries(const std::vector<LegendEntry>& entries) {
  std::vector<LegendEntry> out;
  for (const LegendEntry& e : entries) {
    const bool seen = std::any_of(out.begin(), out.end(),
                                  [&](const LegendEntry& o) { return o.label == e.label; });
    if (!seen) out.push_back(e);
  }
  return out;
}

double legend_width_px(const std::vector<LegendEntry>& entries, double font_px) {
  double widest = 0.0;
  for (const LegendEntry& e : entries) widest = std::max(widest, text_width_px(e.label, font_px));
  return 2.0 * kPadPx + kSymbolPx + kPadPx + widest;
}

double legend_height_px(const std::vector<LegendEntry>& entries, double font_px) {
  return 2.0 * kPadPx + row_px(font_px) * static_cast<double>(unique_entries(entries).size());
}

void draw_legend(SvgCanvas& canvas, double x, double y, const std::vector<LegendEntry>& entries,
                 double font_px) {
  const std::vector<LegendEntry> rows = unique_entries(entries);
  if (rows.empty()) return;
  canvas.group_begin("legend");
  canvas.rect_px(x, y, legend_width_px(rows, font_px), legend_height_px(rows, font_px), "white",
                 "#888888", 0.8);
  for (size_t i = 0; i < rows.size(); ++i) {
    const LegendEntry& e = rows[i];
    const double cy = y + kPadPx + row_px(font_px) * (static_cast<double>(i) + 0.5);
    const double sx = x + kPadPx;
    switch (e.symbol) {
      case LegendSymbol::kLine:
        canvas.line_px(sx, cy, sx + kSymbolPx, cy, e.color, 2.0, e.dash);
        break;
      case LegendSymbol::kMarker:
        canvas.marker_px(sx + kSymbolPx / 2.0, cy, e.marker, 8.0, e.color, e.filled);
        break;
      case LegendSymbol::kFootprint: {
        // A circle outline with a heading line, as the footprints are drawn.
        const double cx = sx + kSymbolPx / 2.0;
        canvas.marker_px(cx, cy, MarkerShape::kCircle, 0.9 * font_px, e.color, false);
        canvas.line_px(cx, cy, cx + 0.9 * font_px, cy, e.color, 1.5, e.dash);
        break;
      }
      case LegendSymbol::kEllipse:
        canvas.line_px(sx, cy, sx + kSymbolPx, cy, e.color, 1.2, e.dash);
        canvas.marker_px(sx + kSymbolPx / 2.0, cy, MarkerShape::kCircle, 0.9 * font_px, e.color,
                         false);
        break;
      case LegendSymbol::kSwatch:  // a filled cell, as a status band draws it
        canvas.rect_px(sx, cy - 0.4 * font_px, kSymbolPx, 0.8 * font_px, e.color, "#555555", 0.5);
        break;
    }
    canvas.text_px(sx + kSymbolPx + kPadPx, cy + 0.35 * font_px, e.label, font_px, kOkabeBlack);
  }
  canvas.group_end();
}

}  // namespace psoloc
