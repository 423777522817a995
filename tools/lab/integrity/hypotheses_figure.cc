#include "tools/lab/integrity/hypotheses_figure.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "tools/psoloc/render/line_plot.h"
#include "tools/psoloc/render/plot_style.h"

namespace psoloc {

namespace {

// Distances below this are drawn at it: a log axis has no zero.
constexpr double kFloorM = 1e-3;

double distance_m(const Pose2& a, const Pose2& b) {
  return std::max(kFloorM, std::hypot(a.x - b.x, a.y - b.y));
}

// The status band's colours, in the order of the legend: light to dark in
// greyscale except LOCALIZED (green, mid) so the two that matter differ most.
struct StatusColor {
  LocalizationStatus status;
  const char* color;
};
constexpr std::array<StatusColor, kLocalizationStatusCount> kStatusColors = {{
    {LocalizationStatus::kLocalized, kOkabeGreen},
    {LocalizationStatus::kAmbiguous, kOkabeOrange},
    {LocalizationStatus::kUnverified, kOkabeVermillion},
    {LocalizationStatus::kLost, kOkabeBlack},
    {LocalizationStatus::kNeedMoreData, "#cccccc"},
}};

}  // namespace

std::string hypotheses_figure_svg(const std::string& title, const std::vector<JudgedScan>& scans) {
  LinePlot plot;
  plot.title = title;
  plot.x_label = "scan [index]";
  plot.y_label = "distance to the truth [m]";
  plot.log_y = true;
  plot.width_px = 900.0;
  plot.height_px = 380.0;
  const double nan = std::nan("");
  // Hypotheses as markers: ranks swap between scans, a line would join different places.
  for (size_t k = 0; k < kFigureHypotheses; ++k) {
    PlotSeries series{"hypothesis " + std::to_string(k + 1), "", {}};
    series.draw = SeriesDraw::kMarkers;
    series.marker_px = k == 0 ? 6.0 : 5.0;
    for (const JudgedScan& s : scans) {
      const auto& h = s.result.hypotheses;
      series.values.push_back(k < h.size() ? distance_m(h[k].pose, s.truth) : nan);
    }
    plot.series.push_back(std::move(series));
  }
  PlotSeries verified{"LOCALIZED pose", kOkabeBlack, {}, std::string()};
  for (const JudgedScan& s : scans) {
    const LocalizationResult& r = s.result;
    verified.values.push_back(r.status == LocalizationStatus::kLocalized && r.has_pose
                                  ? distance_m(r.pose, s.truth)
                                  : nan);
  }
  plot.series.push_back(std::move(verified));

  // The status of every scan; the legend lists the statuses that occur.
  const auto status_slot = [](LocalizationStatus status) {
    return static_cast<size_t>(
        std::find_if(kStatusColors.begin(), kStatusColors.end(),
                     [&](const StatusColor& c) { return c.status == status; }) -
        kStatusColors.begin());
  };
  std::array<int, kLocalizationStatusCount> category{};
  category.fill(-1);
  for (const JudgedScan& s : scans) category[status_slot(s.result.status)] = 0;
  PlotBand band;
  band.label = "status";
  for (size_t i = 0; i < kStatusColors.size(); ++i) {
    if (category[i] < 0) continue;
    category[i] = static_cast<int>(band.categories.size());
    band.categories.push_back({to_string(kStatusColors[i].status), kStatusColors[i].color});
  }
  for (const JudgedScan& s : scans) band.category.push_back(category[status_slot(s.result.status)]);
  plot.bands.push_back(std::move(band));

  PlotPanel count;
  count.y_label = "hypotheses [count]";
  count.height_px = 110.0;
  count.y_min = 0.0;
  PlotSeries n{"number of hypotheses", kOkabeBlue, {}, std::string()};
  n.draw = SeriesDraw::kSteps;
  PlotPanel share;
  share.y_label = "best share [0-1]";
  share.height_px = 110.0;
  share.y_min = 0.0;
  share.y_max = 1.0;
  PlotSeries best{"best hypothesis' share of the evidence", kOkabePurple, {}, std::string("4 2")};
  best.draw = SeriesDraw::kSteps;
  for (const JudgedScan& s : scans) {
    const auto& h = s.result.hypotheses;
    n.values.push_back(static_cast<double>(h.size()));
    best.values.push_back(h.empty() ? nan : h.front().share);
  }
  count.series = {std::move(n)};
  share.series = {std::move(best)};
  plot.panels.push_back(std::move(count));
  plot.panels.push_back(std::move(share));
  plot.notes = {"distances under 1 mm drawn at 1 mm"};
  return render_line_plot_svg(plot);
}

}  // namespace psoloc
