#pragma once

// LinePlot: y against index (fitness per iteration, Fig. 12) as an SVG line chart
// with axes, ticks and a legend.

#include <string>
#include <vector>

namespace psoloc {

struct PlotSeries {
  std::string label;
  std::string color;
  std::vector<double> values;  // y at x = 1, 2, ...; non-finite values are skipped
};

struct LinePlot {
  std::string title;
  std::string x_label;
  std::string y_label;
  std::vector<PlotSeries> series;
  bool log_y = false;  // log10 axis (values <= 0 are skipped)
  double width_px = 640.0;
  double height_px = 400.0;
};

std::string render_line_plot_svg(const LinePlot& plot);

}  // namespace psoloc
