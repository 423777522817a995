#include "tools/psoloc/render/line_plot.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "tools/psoloc/render/axes.h"
#include "tools/psoloc/render/legend.h"
#include "tools/psoloc/render/plot_style.h"
#include "tools/psoloc/render/svg_canvas.h"
#include "tools/psoloc/render/ticks.h"

namespace psoloc {

namespace {

bool usable(double v, bool log_y) { return std::isfinite(v) && (!log_y || v > 0.0); }

// The nearest 1-2-5 value at or below (up = false) or at or above v > 0.
double round_125(double v, bool up) {
  const double decade = std::pow(10.0, std::floor(std::log10(v)));
  const double candidates[] = {decade, 2.0 * decade, 5.0 * decade, 10.0 * decade};
  if (up) {
    for (const double c : candidates) {
      if (c >= v * (1.0 - 1e-12)) return c;
    }
    return 10.0 * decade;
  }
  double best = decade;
  for (const double c : candidates) {
    if (c <= v * (1.0 + 1e-12)) best = c;
  }
  return best;
}

}  // namespace

std::string render_line_plot_svg(const LinePlot& plot) {
  std::vector<LegendEntry> legend;
  std::vector<SeriesStyle> styles;
  for (size_t k = 0; k < plot.series.size(); ++k) {
    SeriesStyle style = series_style(k);
    if (!plot.series[k].color.empty()) style.color = plot.series[k].color;
    if (plot.series[k].dash) style.dash = *plot.series[k].dash;
    styles.push_back(style);
    legend.push_back({plot.series[k].label, LegendSymbol::kLine, style.color, style.dash});
  }
  double side_w = legend_width_px(legend);
  for (const std::string& note : plot.notes) {
    side_w = std::max(side_w, text_width_px(note, kLegendFontPx));
  }
  const Margins margins{70.0, 40.0, side_w + 30.0, 50.0};
  const double plot_w = std::max(100.0, plot.width_px - 70.0 - 30.0);
  const double plot_h = std::max(100.0, plot.height_px - 40.0 - 50.0);
  SvgCanvas canvas({0.0, 0.0}, {plot_w, plot_h}, 1.0, margins);

  double y_min = std::numeric_limits<double>::infinity();
  double y_max = -std::numeric_limits<double>::infinity();
  size_t x_max = 1;
  for (const PlotSeries& s : plot.series) {
    x_max = std::max(x_max, s.values.size());
    for (const double v : s.values) {
      if (!usable(v, plot.log_y)) continue;
      y_min = std::min(y_min, v);
      y_max = std::max(y_max, v);
    }
  }
  if (!std::isfinite(y_min)) {
    y_min = plot.log_y ? 0.1 : 0.0;
    y_max = 1.0;
  }
  std::vector<double> y_ticks;
  double y_step = 0.0;
  if (plot.log_y) {
    // The axis runs from a round value (1, 2 or 5 x 10^k) below the data to one
    // above it, so both ends carry a tick.
    y_min = round_125(y_min, false);
    y_max = round_125(y_max, true);
    if (y_max <= y_min) y_max = round_125(y_min * 1.01, true);
    if (std::log10(y_max / y_min) >= 3.0) {
      // log_ticks keeps only the powers of ten there: end on them.
      y_min = std::pow(10.0, std::floor(std::log10(y_min) + 1e-12));
      y_max = std::pow(10.0, std::ceil(std::log10(y_max) - 1e-12));
    }
    y_ticks = log_ticks(y_min, y_max);
  } else {
    if (y_max - y_min < 1e-12) {
      y_min -= 0.5;
      y_max += 0.5;
    }
    y_step = nice_step(y_min, y_max, 5);
    y_min = std::floor(y_min / y_step) * y_step;
    y_max = std::ceil(y_max / y_step) * y_step;
    y_ticks = nice_ticks(y_min, y_max, 5);
  }
  const double t_min = plot.log_y ? std::log10(y_min) : y_min;
  const double t_max = plot.log_y ? std::log10(y_max) : y_max;
  const double left = canvas.plot_left_px();
  const double top = canvas.plot_top_px();
  const double x_hi = static_cast<double>(std::max<size_t>(x_max, 2));
  const auto sx = [&](double x) { return left + plot_w * x / x_hi; };
  const auto sy = [&](double v) {
    const double t = plot.log_y ? std::log10(v) : v;
    return top + plot_h * (t_max - t) / (t_max - t_min);
  };

  canvas.text_px(canvas.width_px() / 2.0, 24.0, plot.title, 15.0, kOkabeBlack, TextAnchor::kMiddle);
  canvas.group_begin("axes");
  for (const double v : y_ticks) {
    const double p = sy(v);
    canvas.line_px(left, p, left + plot_w, p, "#e0e0e0", 0.6);
    canvas.line_px(left - 5.0, p, left, p, kOkabeBlack, 1.0);
    canvas.text_px(left - 8.0, p + 4.0, tick_label(v, plot.log_y ? v : y_step), kTickFontPx,
                   kOkabeBlack, TextAnchor::kEnd);
  }
  // x is an index: whole steps only.
  const double x_step = std::max(1.0, nice_step(0.0, x_hi, 6));
  for (double x = 0.0; x <= x_hi + 1e-9; x += x_step) {
    const double p = sx(x);
    canvas.line_px(p, top + plot_h, p, top + plot_h + 5.0, kOkabeBlack, 1.0);
    canvas.text_px(p, top + plot_h + 17.0, tick_label(x, x_step), kTickFontPx, kOkabeBlack,
                   TextAnchor::kMiddle);
  }
  canvas.rect_px(left, top, plot_w, plot_h, "none", kOkabeBlack, 1.0, 0.0);
  canvas.text_px(left + plot_w / 2.0, top + plot_h + 38.0, plot.x_label, kAxisTitleFontPx,
                 kOkabeBlack, TextAnchor::kMiddle);
  canvas.text_px(16.0, top + plot_h / 2.0, plot.y_label, kAxisTitleFontPx, kOkabeBlack,
                 TextAnchor::kMiddle, -90.0);
  canvas.group_end();

  for (size_t k = 0; k < plot.series.size(); ++k) {
    const PlotSeries& s = plot.series[k];
    // Broken at gaps; in world units of this canvas (1 px per unit, y up).
    std::vector<Eigen::Vector2d> piece;
    const auto flush = [&] {
      if (piece.size() == 1) {
        canvas.marker(piece.front(), MarkerShape::kCircle, 3.0, styles[k].color, true);
      }
      canvas.polyline(piece, styles[k].color, 2.0, 0.5, styles[k].dash);
      piece.clear();
    };
    for (size_t i = 0; i < s.values.size(); ++i) {
      if (!usable(s.values[i], plot.log_y)) {
        flush();
        continue;
      }
      piece.emplace_back(sx(static_cast<double>(i + 1)) - left, plot_h - (sy(s.values[i]) - top));
    }
    flush();
  }
  const double side_x = left + plot_w + 16.0;
  draw_legend(canvas, side_x, top, legend);
  double side_y = top + legend_height_px(legend) + 4.0;
  for (const std::string& note : plot.notes) {
    side_y += 16.0;
    canvas.text_px(side_x, side_y, note, kLegendFontPx, kOkabeBlack);
  }
  return canvas.str();
}

}  // namespace psoloc
