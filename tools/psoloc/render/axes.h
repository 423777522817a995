#pragma once

// Metric axes for map figures: a frame around the plot area, round ticks (1, 2 or
// 5 x 10^k m) on the bottom and left with labels in metres, light grid lines, axis
// titles; and a scale bar of a round length.

#include <string>

#include "tools/psoloc/render/svg_canvas.h"

namespace psoloc {

inline constexpr double kTickFontPx = 11.0;
inline constexpr double kAxisTitleFontPx = 12.0;
// The margins metric axes need on the left and bottom (ticks, numbers, titles).
inline constexpr double kAxesLeftPx = 62.0;
inline constexpr double kAxesBottomPx = 46.0;

void draw_metric_axes(SvgCanvas& canvas, const std::string& x_title = "x [m]",
                      const std::string& y_title = "y [m]");

// A bar of a round length near a fifth of the plot width, left end at (x_px,
// y_px), with its length written above it. Returns the height it took (px).
double draw_scale_bar(SvgCanvas& canvas, double x_px, double y_px, double max_width_px);

}  // namespace psoloc
