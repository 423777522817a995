#include "tools/lab/real/real_figures.h"

#include <cmath>
#include <limits>

#include "core/eval/localization_metrics.h"
#include "tools/psoloc/render/line_plot.h"
#include "tools/psoloc/render/plot_style.h"
#include "tools/psoloc/render/scene.h"

namespace psoloc {
namespace {

// One palette slot per method, so a method looks the same in every figure.
SeriesStyle run_style(RealMethod method) {
  switch (method) {
    case RealMethod::kPsoAlm:
      return {kEstimateColor, kEstimateDash, MarkerShape::kCircle};
    case RealMethod::kMcl:
      return series_style(1);
    case RealMethod::kHybrid:
      return series_style(3);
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
  plot.title = data.name + ": translational error at the referenced scans";
  plot.x_label = "referenced scan (in log order)";
  plot.y_label = "|p - p_ref| [m] (log scale)";
  plot.log_y = true;
  plot.width_px = 900.0;
  for (const TrackingRun& run : runs) {
    PlotSeries series;
    series.label = to_string(run.method);
    series.color = run_style(run.method).color;
    series.dash = run_style(run.method).dash;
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
