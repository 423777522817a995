#include "tools/psoloc/render/line_plot.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>

#include "tools/psoloc/render/axes.h"
#include "tools/psoloc/render/legend.h"
#include "tools/psoloc/render/plot_style.h"
#include "tools/psoloc/render/svg_canvas.h"
#include "tools/psoloc/render/ticks.h"

namespace psoloc {

namespace {

constexpr double kLeftPx = 70.0;
constexpr double kTopPx = 40.0;
constexpr double kBottomPx = 50.0;
constexpr double kBandPx = 14.0;
constexpr double kBandGapPx = 6.0;
constexpr double kPanelGapPx = 14.0;

bool usable(double v, bool log_y) { return std::isfinite(v) && (!log_y || v > 0.0); }

double x_of(const std::vector<double>& x, size_t i) {
  return x.empty() ? static_cast<double>(i + 1) : x[i];
}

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

// A value axis from round value to round value, so both ends carry a tick.
struct ValueAxis {
  double lo = 0.0;
  double hi = 1.0;
  bool log = false;
  double step = 0.0;  // linear axes
  std::vector<double> ticks;
  // 0 at lo, 1 at hi.
  double fraction(double v) const {
    return log ? (std::log10(v) - std::log10(lo)) / (std::log10(hi) - std::log10(lo))
               : (v - lo) / (hi - lo);
  }
};

ValueAxis value_axis(const std::vector<PlotSeries>& series, bool log_y,
                     std::optional<double> fixed_lo = std::nullopt,
                     std::optional<double> fixed_hi = std::nullopt) {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  for (const PlotSeries& s : series) {
    for (const double v : s.values) {
      if (!usable(v, log_y)) continue;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  if (!std::isfinite(lo)) {
    lo = log_y ? 0.1 : 0.0;
    hi = 1.0;
  }
  if (fixed_lo) lo = *fixed_lo;
  if (fixed_hi) hi = *fixed_hi;
  hi = std::max(hi, lo);
  ValueAxis axis;
  axis.log = log_y;
  if (log_y) {
    lo = round_125(lo, false);
    hi = round_125(hi, true);
    if (hi <= lo) hi = round_125(lo * 1.01, true);
    if (std::log10(hi / lo) >= 3.0) {
      // log_ticks keeps only the powers of ten there: end on them.
      lo = std::pow(10.0, std::floor(std::log10(lo) + 1e-12));
      hi = std::pow(10.0, std::ceil(std::log10(hi) - 1e-12));
    }
    axis.ticks = log_ticks(lo, hi);
  } else {
    if (hi - lo < 1e-12) {
      lo -= 0.5;
      hi += 0.5;
    }
    axis.step = nice_step(lo, hi, 5);
    lo = std::floor(lo / axis.step) * axis.step;
    hi = std::ceil(hi / axis.step) * axis.step;
    axis.ticks = nice_ticks(lo, hi, 5);
  }
  axis.lo = lo;
  axis.hi = hi;
  return axis;
}

// The shared x axis: whole steps from 0 when every x is an index, else round ends.
ValueAxis x_axis(const LinePlot& plot) {
  bool explicit_x = false;
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  const auto take = [&](const std::vector<double>& x, size_t n) {
    explicit_x = explicit_x || !x.empty();
    for (size_t i = 0; i < n; ++i) {
      const double v = x_of(x, i);
      if (!std::isfinite(v)) continue;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  };
  for (const PlotSeries& s : plot.series) take(s.x, s.values.size());
  for (const PlotBand& b : plot.bands) take(b.x, b.category.size());
  for (const PlotPanel& p : plot.panels) {
    for (const PlotSeries& s : p.series) take(s.x, s.values.size());
  }
  ValueAxis axis;
  if (!explicit_x || !std::isfinite(lo)) {
    axis.lo = 0.0;
    axis.hi = std::max(2.0, std::isfinite(hi) ? hi : 2.0);
    axis.step = std::max(1.0, nice_step(0.0, axis.hi, 6));
    for (double x = 0.0; x <= axis.hi + 1e-9; x += axis.step) axis.ticks.push_back(x);
    return axis;
  }
  if (hi - lo < 1e-12) {
    lo -= 0.5;
    hi += 0.5;
  }
  axis.step = nice_step(lo, hi, 6);
  axis.lo = std::floor(lo / axis.step + 1e-9) * axis.step;
  axis.hi = std::ceil(hi / axis.step - 1e-9) * axis.step;
  axis.ticks = nice_ticks(axis.lo, axis.hi, 6);
  return axis;
}

// One panel's frame, y ticks, grid and title; top/height in px.
void draw_value_axis(SvgCanvas& canvas, const ValueAxis& y, const ValueAxis& x, double top,
                     double height, const std::string& title) {
  const double left = canvas.plot_left_px();
  const double right = canvas.plot_right_px();
  for (const double v : y.ticks) {
    const double p = top + height * (1.0 - y.fraction(v));
    canvas.line_px(left, p, right, p, "#e0e0e0", 0.6);
    canvas.line_px(left - 5.0, p, left, p, kOkabeBlack, 1.0);
    canvas.text_px(left - 8.0, p + 4.0, tick_label(v, y.log ? v : y.step), kTickFontPx, kOkabeBlack,
                   TextAnchor::kEnd);
  }
  for (const double v : x.ticks) {
    const double p = left + (right - left) * x.fraction(v);
    canvas.line_px(p, top, p, top + height, "#f0f0f0", 0.6);
  }
  canvas.rect_px(left, top, right - left, height, "none", kOkabeBlack, 1.0, 0.0);
  canvas.text_px(16.0, top + height / 2.0, title, kAxisTitleFontPx, kOkabeBlack,
                 TextAnchor::kMiddle, -90.0);
}

void draw_series(SvgCanvas& canvas, const PlotSeries& s, const SeriesStyle& style,
                 const std::function<double(double)>& sx, const std::function<double(double)>& sy,
                 bool log_y) {
  // Polylines are in the canvas' world units (1 px per unit, y up).
  const double left = canvas.plot_left_px();
  const double bottom = canvas.plot_bottom_px();
  const auto world = [&](double x_px, double y_px) {
    return Eigen::Vector2d(x_px - left, bottom - y_px);
  };
  std::vector<Eigen::Vector2d> piece;
  const auto flush = [&] {
    if (piece.size() == 1)
      canvas.marker(piece.front(), MarkerShape::kCircle, 3.0, style.color, true);
    canvas.polyline(piece, style.color, 2.0, 0.5, style.dash);
    piece.clear();
  };
  for (size_t i = 0; i < s.values.size(); ++i) {
    const double v = s.values[i];
    const double x = x_of(s.x, i);
    if (!usable(v, log_y) || !std::isfinite(x)) {
      if (s.draw != SeriesDraw::kMarkers) flush();
      continue;
    }
    switch (s.draw) {
      case SeriesDraw::kMarkers:
        canvas.marker_px(sx(x), sy(v), style.marker, s.marker_px, style.color, true);
        break;
      case SeriesDraw::kSteps: {
        // Level from this x to the next one's.
        const double next = i + 1 < s.values.size() ? x_of(s.x, i + 1) : x;
        piece.push_back(world(sx(x), sy(v)));
        piece.push_back(world(sx(next), sy(v)));
        break;
      }
      case SeriesDraw::kLine:
        piece.push_back(world(sx(x), sy(v)));
        break;
    }
  }
  flush();
}

LegendEntry legend_entry(const PlotSeries& s, const SeriesStyle& style) {
  if (s.draw == SeriesDraw::kMarkers) {
    return {s.label, LegendSymbol::kMarker, style.color, "", style.marker, true};
  }
  return {s.label, LegendSymbol::kLine, style.color, style.dash};
}

}  // namespace

std::string render_line_plot_svg(const LinePlot& plot) {
  // Styles by one running index over every panel, so no two series look alike.
  size_t index = 0;
  const auto style_of = [&](const PlotSeries& s) {
    SeriesStyle style = series_style(index++);
    if (!s.color.empty()) style.color = s.color;
    if (s.dash) style.dash = *s.dash;
    return style;
  };
  std::vector<LegendEntry> legend;
  std::vector<SeriesStyle> first_styles;
  for (const PlotSeries& s : plot.series) {
    first_styles.push_back(style_of(s));
    legend.push_back(legend_entry(s, first_styles.back()));
  }
  for (const PlotBand& b : plot.bands) {
    for (const BandCategory& c : b.categories) {
      legend.push_back({c.label, LegendSymbol::kSwatch, c.color});
    }
  }
  std::vector<std::vector<SeriesStyle>> panel_styles;
  for (const PlotPanel& p : plot.panels) {
    panel_styles.emplace_back();
    for (const PlotSeries& s : p.series) {
      panel_styles.back().push_back(style_of(s));
      legend.push_back(legend_entry(s, panel_styles.back().back()));
    }
  }
  legend = unique_entries(legend);
  double side_w = legend_width_px(legend);
  for (const std::string& note : plot.notes) {
    side_w = std::max(side_w, text_width_px(note, kLegendFontPx));
  }
  const double first_h = std::max(100.0, plot.height_px - kTopPx - kBottomPx);
  double total_h = first_h + static_cast<double>(plot.bands.size()) * (kBandGapPx + kBandPx);
  for (const PlotPanel& p : plot.panels) total_h += kPanelGapPx + std::max(60.0, p.height_px);
  const double plot_w = std::max(100.0, plot.width_px - kLeftPx - 30.0);
  const Margins margins{kLeftPx, kTopPx, side_w + 30.0, kBottomPx};
  SvgCanvas canvas({0.0, 0.0}, {plot_w, total_h}, 1.0, margins);
  const double left = canvas.plot_left_px();
  const double top = canvas.plot_top_px();

  const ValueAxis x = x_axis(plot);
  const auto sx = [&](double v) { return left + plot_w * x.fraction(v); };

  canvas.text_px(canvas.width_px() / 2.0, 24.0, plot.title, 15.0, kOkabeBlack, TextAnchor::kMiddle);
  canvas.group_begin("axes");
  const ValueAxis y = value_axis(plot.series, plot.log_y);
  draw_value_axis(canvas, y, x, top, first_h, plot.y_label);
  // Bands and lower panels: where each one starts.
  double cursor = top + first_h;
  std::vector<double> band_tops;
  for (const PlotBand& b : plot.bands) {
    cursor += kBandGapPx;
    band_tops.push_back(cursor);
    canvas.text_px(left - 8.0, cursor + kBandPx - 3.0, b.label, kTickFontPx, kOkabeBlack,
                   TextAnchor::kEnd);
    cursor += kBandPx;
  }
  std::vector<ValueAxis> panel_axes;
  std::vector<double> panel_tops;
  for (const PlotPanel& p : plot.panels) {
    cursor += kPanelGapPx;
    const double h = std::max(60.0, p.height_px);
    panel_axes.push_back(value_axis(p.series, p.log_y, p.y_min, p.y_max));
    panel_tops.push_back(cursor);
    draw_value_axis(canvas, panel_axes.back(), x, cursor, h, p.y_label);
    cursor += h;
  }
  // The x axis under the last part.
  const double bottom = canvas.plot_bottom_px();
  for (const double v : x.ticks) {
    const double p = sx(v);
    canvas.line_px(p, bottom, p, bottom + 5.0, kOkabeBlack, 1.0);
    canvas.text_px(p, bottom + 17.0, tick_label(v, x.step), kTickFontPx, kOkabeBlack,
                   TextAnchor::kMiddle);
  }
  canvas.text_px(left + plot_w / 2.0, bottom + 38.0, plot.x_label, kAxisTitleFontPx, kOkabeBlack,
                 TextAnchor::kMiddle);
  canvas.group_end();

  for (size_t k = 0; k < plot.series.size(); ++k) {
    draw_series(
        canvas, plot.series[k], first_styles[k], sx,
        [&](double v) { return top + first_h * (1.0 - y.fraction(v)); }, plot.log_y);
  }
  for (size_t b = 0; b < plot.bands.size(); ++b) {
    const PlotBand& band = plot.bands[b];
    // A cell is as wide as the typical spacing of the band's x; runs of one
    // category are one rectangle.
    std::vector<double> gaps;
    for (size_t i = 1; i < band.category.size(); ++i) {
      gaps.push_back(x_of(band.x, i) - x_of(band.x, i - 1));
    }
    double cell = 1.0;
    if (!gaps.empty()) {
      std::nth_element(gaps.begin(), gaps.begin() + static_cast<long>(gaps.size() / 2), gaps.end());
      cell = std::max(1e-9, gaps[gaps.size() / 2]);
    }
    canvas.group_begin("band");
    size_t i = 0;
    while (i < band.category.size()) {
      size_t j = i;
      while (j + 1 < band.category.size() && band.category[j + 1] == band.category[i]) ++j;
      const int c = band.category[i];
      if (c >= 0 && static_cast<size_t>(c) < band.categories.size()) {
        const double x0 = std::max(left, sx(x_of(band.x, i) - cell / 2.0));
        const double x1 = std::min(left + plot_w, sx(x_of(band.x, j) + cell / 2.0));
        if (x1 > x0) {
          canvas.rect_px(x0, band_tops[b], x1 - x0, kBandPx,
                         band.categories[static_cast<size_t>(c)].color, "none", 0.0);
        }
      }
      i = j + 1;
    }
    canvas.rect_px(left, band_tops[b], plot_w, kBandPx, "none", kOkabeBlack, 0.8, 0.0);
    canvas.group_end();
  }
  for (size_t p = 0; p < plot.panels.size(); ++p) {
    const double h = std::max(60.0, plot.panels[p].height_px);
    for (size_t k = 0; k < plot.panels[p].series.size(); ++k) {
      draw_series(
          canvas, plot.panels[p].series[k], panel_styles[p][k], sx,
          [&](double v) { return panel_tops[p] + h * (1.0 - panel_axes[p].fraction(v)); },
          plot.panels[p].log_y);
    }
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
