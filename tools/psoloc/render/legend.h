#pragma once

// A legend box drawn in a figure's margin, so it never covers data and labels
// never have to sit next to what they name.

#include <string>
#include <vector>

#include "tools/psoloc/render/plot_style.h"
#include "tools/psoloc/render/svg_canvas.h"

namespace psoloc {

enum class LegendSymbol { kLine, kMarker, kFootprint, kEllipse, kSwatch };

struct LegendEntry {
  std::string label{};
  LegendSymbol symbol = LegendSymbol::kLine;
  std::string color = kOkabeBlack;
  std::string dash{};  // for lines, footprints and ellipses
  MarkerShape marker = MarkerShape::kCircle;
  bool filled = true;  // for markers
};

inline constexpr double kLegendFontPx = 12.0;

double legend_width_px(const std::vector<LegendEntry>& entries, double font_px = kLegendFontPx);
double legend_height_px(const std::vector<LegendEntry>& entries, double font_px = kLegendFontPx);

// The legend with its top-left corner at (x_px, y_px). Entries with the same label
// are drawn once.
void draw_legend(SvgCanvas& canvas, double x_px, double y_px,
                 const std::vector<LegendEntry>& entries, double font_px = kLegendFontPx);

// Entries with duplicate labels removed, first kept.
std::vector<LegendEntry> unique_entries(const std::vector<LegendEntry>& entries);

}  // namespace psoloc
