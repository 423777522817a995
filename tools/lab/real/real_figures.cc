#include "tools/lab/real/real_figures.h"

#include <cmath>
#include <limits>

#include "core/eval/localization_metrics.h"
#include "tools/psoloc/render/line_plot.h"
#include "tools/psoloc/render/scene.h"
#include "tools/psoloc/render/svg_canvas.h"

namespace psoloc {
namespace {

const char* run_color(RealMethod method) {
  switch (method) {
    case RealMethod::kPsoAlm:
      return kEstimateColor;
    case RealMethod::kMcl:
      return "#1f5fd6";
    case RealMethod::kHybrid:
      return "#b8860b";
  }
  return "#000000";
}

// A path as polylines, broken where consecutive points jump (> max_step_m) or
// where a point is missing.
void draw_path(SvgCanvas& canvas, const std::vector<std::optional<Eigen::Vector2d>>& points,
               const std::string& color, double width_px, double max_step_m) {
  std::vector<Eigen::Vector2d> piece;
  const auto flush = [&] {
    canvas.polyline(piece, color, width_px);
    piece.clear();
  };
  for (const std::optional<Eigen::Vector2d>& p : points) {
    if (!p || (!piece.empty() && (*p - piece.back()).norm() > max_step_m)) flush();
    if (p) piece.push_back(*p);
  }
  flush();
}

}  // namespace

Result<std::string> trajectory_figure_svg(const RealDataset& data,
                                          const std::vector<TrackingRun>& runs) {
  const OccupancyGrid& grid = data.map;
  const auto [lo, hi] = grid.bounds();
  const double ppm = 900.0 / std::max(hi.x() - lo.x(), hi.y() - lo.y());
  SvgCanvas canvas(lo, hi, ppm, 30.0);
  Result<std::vector<uint8_t>> png = occupancy_grid_png(grid);
  if (!png.ok()) return make_error(png.error());
  canvas.png_image(grid.origin, grid.width * grid.resolution_m, grid.height * grid.resolution_m,
                   *png);
  std::vector<std::optional<Eigen::Vector2d>> reference;
  for (const Pose2& p : data.reference) reference.emplace_back(p.translation());
  draw_path(canvas, reference, kTruthColor, 2.5, 1.0);
  double legend_y = 18.0;
  canvas.text_px(10.0, legend_y, data.name + ": reference (GMapping, green)", 13.0, kTruthColor);
  for (const TrackingRun& run : runs) {
    std::vector<std::optional<Eigen::Vector2d>> path;
    for (const ScanRecord& s : run.scans) {
      if (s.status == LocalizationStatus::kLocalized && s.has_pose) {
        path.emplace_back(s.pose.translation());
      } else {
        path.emplace_back(std::nullopt);
      }
    }
    draw_path(canvas, path, run_color(run.method), 1.2, 1.0);
    legend_y += 16.0;
    canvas.text_px(10.0, legend_y, to_string(run.method) + " verified poses", 13.0,
                   run_color(run.method));
  }
  return canvas.str();
}

std::string error_figure_svg(const RealDataset& data, const std::vector<TrackingRun>& runs) {
  LinePlot plot;
  plot.title = data.name + ": translational error at the referenced scans";
  plot.x_label = "referenced scan (in log order)";
  plot.y_label = "|p - p_ref| [m]";
  plot.log_y = true;
  plot.width_px = 900.0;
  for (const TrackingRun& run : runs) {
    PlotSeries series;
    series.label = to_string(run.method);
    series.color = run_color(run.method);
    for (size_t i = 0; i < run.scans.size(); ++i) {
      if (!data.referenced[i]) continue;
      const ScanRecord& s = run.scans[i];
      series.values.push_back(s.status == LocalizationStatus::kLocalized && s.has_pose
                                  ? pose_error(s.pose, data.reference[i]).translation_m()
                                  : std::numeric_limits<double>::quiet_NaN());
    }
    plot.series.push_back(std::move(series));
  }
  return render_line_plot_svg(plot);
}

}  // namespace psoloc
