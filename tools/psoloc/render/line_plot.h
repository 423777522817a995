#pragma once

// LinePlot: y against x (fitness per iteration, Fig. 12; error over time) as an SVG
// chart in the figure style of plot_style.h: round ticks (log axes at powers of ten
// and 2x/5x), axis titles, a legend outside the plot area, and series that differ
// in dash as well as colour. Under the first panel it can stack status bands (one
// coloured cell per x: a status per scan) and further panels sharing the x axis
// (a hypothesis count per scan).

#include <optional>
#include <string>
#include <vector>

namespace psoloc {

enum class SeriesDraw {
  kLine,     // a polyline, broken at gaps
  kMarkers,  // a dot per value (thousands of noisy samples stay readable)
  kSteps,    // a step line (counts)
};

struct PlotSeries {
  std::string label{};
  std::string color{};                // "" = the palette's colour for this series' index
  std::vector<double> values{};       // y; non-finite values are skipped (gaps)
  std::optional<std::string> dash{};  // unset = the palette's dash for this index ("" solid)
  std::vector<double> x{};            // x of each value; empty = 1, 2, 3, ...
  SeriesDraw draw = SeriesDraw::kLine;
  double marker_px = 3.0;  // kMarkers: size (the shape is the palette's for this index)
};

struct BandCategory {
  std::string label{};  // legend row, e.g. "LOCALIZED"
  std::string color{};
};

// A strip of cells under the first panel: cell i at x[i] (empty x = 1, 2, ...)
// coloured by categories[category[i]] (-1 = blank).
struct PlotBand {
  std::string label{};  // at its left, e.g. "status"
  std::vector<BandCategory> categories{};
  std::vector<int> category{};
  std::vector<double> x{};
};

// A further panel under the bands, with its own y axis and the shared x axis.
struct PlotPanel {
  std::string y_label{};
  std::vector<PlotSeries> series{};
  bool log_y = false;
  double height_px = 150.0;
  // The axis' ends, when the quantity has natural ones (a share: 0 and 1; a count:
  // 0); unset = from the data.
  std::optional<double> y_min{};
  std::optional<double> y_max{};
};

struct LinePlot {
  std::string title{};
  std::string x_label{};
  std::string y_label{};  // of the first panel
  std::vector<PlotSeries> series{};
  bool log_y = false;  // log10 axis (values <= 0 are skipped)
  double width_px = 640.0;
  double height_px = 400.0;  // of the first panel with title and x axis
  // Lines of text under the legend (e.g. "stopped early at 37 iterations").
  std::vector<std::string> notes{};
  std::vector<PlotBand> bands{};
  std::vector<PlotPanel> panels{};
};

std::string render_line_plot_svg(const LinePlot& plot);

}  // namespace psoloc
