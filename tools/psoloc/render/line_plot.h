#pragma once

// LinePlot: y against index (fitness per iteration, Fig. 12; error per scan) as an
// SVG chart in the figure style of plot_style.h: round ticks (log axes at powers
// of ten and 2x/5x), axis titles, a legend outside the plot area, and series that
// differ in dash as well as colour.

#include <optional>
#include <string>
#include <vector>

namespace psoloc {

struct PlotSeries {
  std::string label{};
  std::string color{};                // "" = the palette's colour for this series' index
  std::vector<double> values{};       // y at x = 1, 2, ...; non-finite values are skipped (gaps)
  std::optional<std::string> dash{};  // unset = the palette's dash for this index ("" solid)
};

struct LinePlot {
  std::string title{};
  std::string x_label{};
  std::string y_label{};
  std::vector<PlotSeries> series{};
  bool log_y = false;  // log10 axis (values <= 0 are skipped)
  double width_px = 640.0;
  double height_px = 400.0;
  // Lines of text under the legend (e.g. "stopped early at 37 iterations").
  std::vector<std::string> notes{};
};

std::string render_line_plot_svg(const LinePlot& plot);

}  // namespace psoloc
