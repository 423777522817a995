#include "tools/psoloc/render/line_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "tools/psoloc/render/svg_canvas.h"

namespace psoloc {

namespace {

bool usable(double v, bool log_y) { return std::isfinite(v) && (!log_y || v > 0.0); }

std::string tick_text(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g", v);
  return buffer;
}

}  // namespace

std::string render_line_plot_svg(const LinePlot& plot) {
  constexpr double kLeft = 70.0;
  constexpr double kRight = 20.0;
  constexpr double kTop = 40.0;
  constexpr double kBottom = 50.0;
  const double w = plot.width_px;
  const double h = plot.height_px;
  const double plot_w = w - kLeft - kRight;
  const double plot_h = h - kTop - kBottom;

  double y_min = std::numeric_limits<double>::infinity();
  double y_max = -std::numeric_limits<double>::infinity();
  size_t x_max = 1;
  for (const PlotSeries& s : plot.series) {
    x_max = std::max(x_max, s.values.size());
    for (const double v : s.values) {
      if (!usable(v, plot.log_y)) continue;
      const double y = plot.log_y ? std::log10(v) : v;
      y_min = std::min(y_min, y);
      y_max = std::max(y_max, y);
    }
  }
  if (!std::isfinite(y_min)) {
    y_min = 0.0;
    y_max = 1.0;
  }
  if (y_max - y_min < 1e-12) {
    y_min -= 0.5;
    y_max += 0.5;
  }
  const auto sx = [&](double x) {
    return kLeft + plot_w * (x - 1.0) / std::max(1.0, static_cast<double>(x_max) - 1.0);
  };
  const auto sy = [&](double y) { return kTop + plot_h * (y_max - y) / (y_max - y_min); };

  std::string body;
  body +=
      "<rect x=\"0\" y=\"0\" width=\"" + px(w) + "\" height=\"" + px(h) + "\" fill=\"white\"/>\n";
  body += "<text x=\"" + px(w / 2) +
          "\" y=\"22\" text-anchor=\"middle\" font-family=\"sans-serif\" font-size=\"15\">" +
          svg_escape(plot.title) + "</text>\n";
  // Axes and ticks.
  body += "<line x1=\"" + px(kLeft) + "\" y1=\"" + px(kTop + plot_h) + "\" x2=\"" +
          px(kLeft + plot_w) + "\" y2=\"" + px(kTop + plot_h) + "\" stroke=\"black\"/>\n";
  body += "<line x1=\"" + px(kLeft) + "\" y1=\"" + px(kTop) + "\" x2=\"" + px(kLeft) + "\" y2=\"" +
          px(kTop + plot_h) + "\" stroke=\"black\"/>\n";
  for (int i = 0; i <= 5; ++i) {
    const double y = y_min + (y_max - y_min) * i / 5.0;
    const double value = plot.log_y ? std::pow(10.0, y) : y;
    body += "<line x1=\"" + px(kLeft - 4) + "\" y1=\"" + px(sy(y)) + "\" x2=\"" +
            px(kLeft + plot_w) + "\" y2=\"" + px(sy(y)) + "\" stroke=\"#dddddd\"/>\n";
    body += "<text x=\"" + px(kLeft - 6) + "\" y=\"" + px(sy(y) + 4) +
            "\" text-anchor=\"end\" font-family=\"sans-serif\" font-size=\"11\">" +
            tick_text(value) + "</text>\n";
    const double x = 1.0 + (static_cast<double>(x_max) - 1.0) * i / 5.0;
    body += "<text x=\"" + px(sx(x)) + "\" y=\"" + px(kTop + plot_h + 16) +
            "\" text-anchor=\"middle\" font-family=\"sans-serif\" font-size=\"11\">" +
            tick_text(std::round(x)) + "</text>\n";
  }
  body += "<text x=\"" + px(kLeft + plot_w / 2) + "\" y=\"" + px(h - 12) +
          "\" text-anchor=\"middle\" font-family=\"sans-serif\" font-size=\"12\">" +
          svg_escape(plot.x_label) + "</text>\n";
  body += "<text x=\"16\" y=\"" + px(kTop + plot_h / 2) +
          "\" text-anchor=\"middle\" font-family=\"sans-serif\" font-size=\"12\" "
          "transform=\"rotate(-90 16 " +
          px(kTop + plot_h / 2) + ")\">" + svg_escape(plot.y_label) + "</text>\n";

  for (size_t k = 0; k < plot.series.size(); ++k) {
    const PlotSeries& s = plot.series[k];
    std::string points;
    for (size_t i = 0; i < s.values.size(); ++i) {
      if (!usable(s.values[i], plot.log_y)) continue;
      const double y = plot.log_y ? std::log10(s.values[i]) : s.values[i];
      points += px(sx(static_cast<double>(i + 1))) + "," + px(sy(y)) + " ";
    }
    body += "<polyline fill=\"none\" stroke=\"" + svg_escape(s.color) +
            "\" stroke-width=\"2\" points=\"" + points + "\"/>\n";
    const double ly = kTop + 14.0 + 16.0 * static_cast<double>(k);
    body += "<line x1=\"" + px(kLeft + plot_w - 200) + "\" y1=\"" + px(ly - 4) + "\" x2=\"" +
            px(kLeft + plot_w - 180) + "\" y2=\"" + px(ly - 4) + "\" stroke=\"" +
            svg_escape(s.color) + "\" stroke-width=\"2\"/>\n";
    body += "<text x=\"" + px(kLeft + plot_w - 175) + "\" y=\"" + px(ly) +
            "\" font-family=\"sans-serif\" font-size=\"11\">" + svg_escape(s.label) + "</text>\n";
  }
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
         "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" +
         px(w) + "\" height=\"" + px(h) + "\" viewBox=\"0 0 " + px(w) + " " + px(h) + "\">\n" +
         body + "</svg>\n";
}

}  // namespace psoloc
