#include "tools/lab/real/real_figures.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/common/sample_stats.h"
#include "core/eval/localization_metrics.h"
#include "tools/lab/report/report_writer.h"
#include "tools/psoloc/render/line_plot.h"
#include "tools/psoloc/render/plot_style.h"
#include "tools/psoloc/render/scene.h"

namespace psoloc {
namespace {

// One style per method, so a method looks the same in every figure; the colours
// differ in lightness too (vermillion, sky blue, green), so they stay apart in
// greyscale and for colour-blind readers, and from the dark blue reference.
SeriesStyle run_style(RealMethod method) {
  switch (method) {
    case RealMethod::kPsoAlm:
      return {kEstimateColor, kEstimateDash, MarkerShape::kCircle};
    case RealMethod::kMcl:
      return {kOkabeSkyBlue, "2 2", MarkerShape::kSquare};
    case RealMethod::kHybrid:
      return {kOkabeGreen, "8 3 2 3", MarkerShape::kTriangle};
  }
  return series_style(6);
}

// A path as pieces, broken where a point is missing (no verified pose).
void add_path(Scene& scene, const std::vector<std::optional<Eigen::Vector2d>>& points,
              const SeriesStyle& style, double width_px, const std::string& legend) {
  ScenePath piece{{}, style.color, style.dash, width_px, 1.0, legend};
  for (const std::optional<Eigen::Vector2d>& p : points) {
    if (!p) {
      if (piece.points.size() >= 2) scene.paths.push_back(piece);
      piece.points.clear();
      continue;
    }
    piece.points.push_back(*p);
  }
  if (piece.points.size() >= 2) scene.paths.push_back(piece);
}

}  // namespace

Result<std::string> trajectory_figure_svg(const RealDataset& data,
                                          const std::vector<TrackingRun>& runs) {
  Scene scene;
  scene.map = data.map;
  scene.title = data.name + ": the reference path and each method's verified poses";
  std::vector<std::optional<Eigen::Vector2d>> reference;
  for (const Pose2& p : data.reference) reference.emplace_back(p.translation());
  add_path(scene, reference, {kTruthColor, kTruthDash, MarkerShape::kCircle}, 2.5,
           "reference (GMapping-corrected)");
  for (const TrackingRun& run : runs) {
    std::vector<std::optional<Eigen::Vector2d>> path;
    for (const ScanRecord& s : run.scans) {
      if (s.status == LocalizationStatus::kLocalized && s.has_pose) {
        path.emplace_back(s.pose.translation());
      } else {
        path.emplace_back(std::nullopt);
      }
    }
    add_path(scene, path, run_style(run.method), 1.2, to_string(run.method) + " verified poses");
  }
  return render_scene_svg(scene);
}

std::string error_figure_svg(const RealDataset& data, const std::vector<TrackingRun>& runs) {
  LinePlot plot;
  plot.title = data.name + ": translational error of the verified poses at the referenced scans";
  plot.x_label = "time since the log's first scan [s]";
  plot.y_label = "|p - p_ref| [m] (log scale)";
  plot.log_y = true;
  plot.width_px = 1000.0;
  const double t0 = data.log.scans.empty() ? 0.0 : data.log.scans.front().timestamp_s;
  for (const TrackingRun& run : runs) {
    const SeriesStyle style = run_style(run.method);
    PlotSeries series;
    series.color = style.color;
    series.dash = style.dash;
    // One dot per scan: hundreds of noisy samples stay readable, a line would not.
    series.draw = SeriesDraw::kMarkers;
    series.marker_px = 3.5;
    for (size_t i = 0; i < run.scans.size() && i < data.log.scans.size(); ++i) {
      if (!data.referenced[i]) continue;
      const ScanRecord& s = run.scans[i];
      series.x.push_back(data.log.scans[i].timestamp_s - t0);
      series.values.push_back(s.status == LocalizationStatus::kLocalized && s.has_pose
                                  ? pose_error(s.pose, data.reference[i]).translation_m()
                                  : std::numeric_limits<double>::quiet_NaN());
    }
    const size_t verified = static_cast<size_t>(std::count_if(
        series.values.begin(), series.values.end(), [](double v) { return std::isfinite(v); }));
    series.label = to_string(run.method) + " (median " + fixed(100.0 * median(series.values), 1) +
                   " cm, " + std::to_string(verified) + " of " +
                   std::to_string(series.values.size()) + " verified)";
    plot.series.push_back(std::move(series));
  }
  return render_line_plot_svg(plot);
}

}  // namespace psoloc
