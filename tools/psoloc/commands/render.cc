// `psoloc render`: a run on its map as an SVG figure (tools/psoloc/render/scene.h):
// the true path when the log has TRUEPOS, the estimated path from --report (verified
// poses solid, unverified hollow) or --traj, footprints of the robot's radius at
// --scans or every --stride scans, those scans' endpoints, covariance ellipses and
// hypotheses (from the report's companion R.hypotheses.csv, hollow, sized by share),
// metric axes, a scale bar and a legend. With --swarm, a fresh run's final
// particles on one scan. --png rasterizes the same SVG (librsvg + cairo).

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <string>

#include "core/eval/localization_metrics.h"
#include "core/eval/trajectory_eval.h"
#include "core/io/carmen_log.h"
#include "core/io/hypotheses_csv.h"
#include "core/io/map_file.h"
#include "core/localize/make_localizer.h"
#include "core/scan/beam_selection.h"
#include "tools/psoloc/commands/commands.h"
#include "tools/psoloc/render/estimate_files.h"
#include "tools/psoloc/render/png_export.h"
#include "tools/psoloc/render/scene.h"
#include "tools/psoloc/run/command_error.h"
#include "tools/psoloc/run/config_options.h"

namespace psoloc {

namespace {

// The radius of a 2-D Gaussian's 95 % ellipse in sigmas: sqrt(chi2(2 dof, 0.95)).
const double kEllipse95 = std::sqrt(-2.0 * std::log(0.05));

struct RenderOptions {
  std::string map_path;
  std::string log_path;
  std::string traj_path;
  std::string report_path;
  std::optional<size_t> scan;  // --scan: one scan (kept for the one-scan figure)
  std::vector<size_t> scans;   // --scans 0,5,9
  size_t stride = 0;           // --stride N: a footprint every N scans
  double robot_radius_m = 0.25;
  bool swarm = false;
  bool png = false;
  double png_scale = 1.0;  // PNG pixels per SVG pixel
  std::string title;
  std::string out_path;  // default render.svg, or render.png with --png
  ConfigOptions config;
};

// What the run says about one scan.
struct Estimate {
  Pose2 pose{};
  bool verified = true;
  std::string status = "LOCALIZED";
  int hypotheses = 0;
  std::optional<Eigen::Vector3d> sigma{};
  double cov_xy = 0.0;  // m^2
};

// Hypothesis markers in three bins of evidence share: size and colour both say
// how much of the evidence a candidate holds.
struct ShareBin {
  double min_share;
  double size_px;
  const char* color;
  const char* legend;
};
const ShareBin kShareBins[] = {
    {0.5, 15.0, kHypothesisColor, "hypothesis, share >= 50 %"},
    {0.1, 11.0, kHypothesisColor, "hypothesis, share 10-50 %"},
    {0.0, 8.0, "#888888", "hypothesis, share < 10 %"},
};

// Where a path is broken: a step much longer than the run's typical one is a
// relocalization (or a gap in the log), not motion. At least 1 m, so a log with
// one scan per M-pose keeps its path whole.
double path_break_m(const std::vector<Eigen::Vector2d>& points) {
  std::vector<double> steps;
  for (size_t i = 1; i < points.size(); ++i) steps.push_back((points[i] - points[i - 1]).norm());
  if (steps.empty()) return 0.0;
  std::nth_element(steps.begin(), steps.begin() + static_cast<long>(steps.size() / 2), steps.end());
  return std::max(1.0, 5.0 * steps[steps.size() / 2]);
}

void run_render(const RenderOptions& options) {
  // Fail before any work when the PNG cannot be made.
  if (options.png && !png_export_available()) throw CommandError(svg_to_png("").error());
  const std::string out_path =
      !options.out_path.empty() ? options.out_path : (options.png ? "render.png" : "render.svg");
  Result<Map> map = load_map(options.map_path);
  if (!map.ok()) throw CommandError(map.error());

  std::set<size_t> chosen(options.scans.begin(), options.scans.end());
  if (options.scan) chosen.insert(*options.scan);
  std::optional<CarmenLog> log;
  if (!options.log_path.empty()) {
    Result<CarmenLog> read = read_carmen_log(options.log_path);
    if (!read.ok()) throw CommandError(read.error());
    log = std::move(read).value();
    for (const size_t s : chosen) {
      if (s >= log->scans.size()) {
        throw CommandError("--scans " + std::to_string(s) + ": the log has only " +
                           std::to_string(log->scans.size()) + " scans");
      }
    }
  } else if (options.swarm) {
    throw CommandError("--swarm needs --log (the scan to localize)");
  }

  // Estimates by scan index: a report carries status and covariance; a TUM file
  // holds verified poses only, matched to the log's scans by timestamp.
  std::map<size_t, Estimate> estimates;
  std::map<size_t, std::vector<HypothesisRow>> hypotheses;  // by scan, from the report's companion
  if (!options.report_path.empty()) {
    Result<std::vector<ReportRow>> rows = read_report_rows(options.report_path);
    if (!rows.ok()) throw CommandError(rows.error());
    for (const ReportRow& row : *rows) {
      if (!row.has_pose) continue;
      estimates[row.scan] = {
          row.pose, row.status == "LOCALIZED", row.status, row.hypotheses, row.sigma, row.cov_xy};
    }
    const std::filesystem::path hypotheses_path = hypotheses_csv_path(options.report_path);
    if (std::filesystem::exists(hypotheses_path)) {
      Result<std::vector<HypothesisRow>> read = read_hypotheses_csv(hypotheses_path);
      if (!read.ok()) throw CommandError(read.error());
      for (HypothesisRow& h : *read) hypotheses[h.scan].push_back(h);
    }
  } else if (!options.traj_path.empty()) {
    Result<Trajectory> trajectory = read_tum_trajectory(options.traj_path);
    if (!trajectory.ok()) throw CommandError(trajectory.error());
    if (log) {
      size_t next = 0;
      for (const StampedPose& p : *trajectory) {
        while (next < log->scans.size() && log->scans[next].timestamp_s < p.timestamp_s - 1e-5) {
          ++next;
        }
        if (next < log->scans.size() &&
            std::abs(log->scans[next].timestamp_s - p.timestamp_s) <= 1e-5) {
          estimates[next] = {p.pose};
        }
      }
      if (estimates.empty() && !trajectory->empty()) {
        throw CommandError(options.traj_path + ": no pose matches a scan timestamp of " +
                           options.log_path + " (is it that log's trajectory?)");
      }
    } else {
      for (size_t i = 0; i < trajectory->size(); ++i) estimates[i] = {(*trajectory)[i].pose};
    }
  }
  size_t scan_count = log ? log->scans.size() : 0;
  if (!estimates.empty()) scan_count = std::max(scan_count, estimates.rbegin()->first + 1);
  if (options.stride > 0) {
    for (size_t s = 0; s < scan_count; s += options.stride) chosen.insert(s);
  }
  if (chosen.empty() && !estimates.empty()) chosen.insert(estimates.rbegin()->first);
  // Scan endpoints only where the user named scans: a stride would bury the map.
  std::set<size_t> with_points(options.scans.begin(), options.scans.end());
  if (options.scan) with_points.insert(*options.scan);
  if (with_points.empty() && options.stride == 0) with_points = chosen;

  Scene scene;
  scene.map = *map;
  scene.robot_radius_m = options.robot_radius_m;
  const std::string map_name = std::filesystem::path(options.map_path).filename().string();
  scene.title = !options.title.empty() ? options.title : map_name;
  if (options.title.empty() && log) {
    scene.title += ", " + std::filesystem::path(options.log_path).filename().string() + " (" +
                   std::to_string(log->scans.size()) + " scans)";
  }

  ScenePath truth_path{{}, kTruthColor, kTruthDash, 2.0, 0.0, "true path (TRUEPOS)"};
  std::vector<PoseError> errors;
  if (log) {
    for (size_t i = 0; i < log->scans.size(); ++i) {
      const LogScan& s = log->scans[i];
      if (!s.true_pose) continue;
      truth_path.points.push_back(s.true_pose->translation());
      const auto e = estimates.find(i);
      if (e != estimates.end() && e->second.verified) {
        errors.push_back(pose_error(e->second.pose, *s.true_pose));
      }
    }
  }
  truth_path.break_m = path_break_m(truth_path.points);
  if (truth_path.points.size() >= 2) scene.paths.push_back(truth_path);
  ScenePath estimate_path{{}, kEstimateColor, kEstimateDash, 1.2, 0.0, "estimated path"};
  SceneMarkers verified{{},  MarkerShape::kCircle,       5.0, kEstimateColor, true,
                        4.0, "verified pose (LOCALIZED)"};
  SceneMarkers unverified{{},
                          MarkerShape::kCircle,
                          6.0,
                          kEstimateColor,
                          false,
                          4.0,
                          "unverified pose (UNVERIFIED, AMBIGUOUS)"};
  int verified_count = 0;
  for (const auto& [index, e] : estimates) {
    (e.verified ? verified : unverified).points.push_back(e.pose.translation());
    if (e.verified) {
      ++verified_count;
      estimate_path.points.push_back(e.pose.translation());
    }
  }
  estimate_path.break_m = path_break_m(estimate_path.points);
  if (estimate_path.points.size() >= 2) scene.paths.push_back(estimate_path);
  scene.markers = {verified, unverified};

  // The hypotheses of the chosen scans: hollow, with a heading tick, sized by share.
  std::vector<SceneMarkers> hypothesis_markers;
  for (const ShareBin& bin : kShareBins) {
    SceneMarkers m{{}, MarkerShape::kCircle, bin.size_px, bin.color, false, 0.0, bin.legend};
    m.css_class = "hypotheses";
    hypothesis_markers.push_back(m);
  }
  const LocalizerConfig config = resolve_config(options.config);
  for (const size_t s : chosen) {
    const LogScan* scan = log && s < log->scans.size() ? &log->scans[s] : nullptr;
    const auto e = estimates.find(s);
    if (scan && scan->true_pose) {
      scene.robots.push_back({*scan->true_pose, kTruthColor, "", "true footprint", kTruthDash});
    }
    if (e != estimates.end()) {
      std::string label = "scan " + std::to_string(s);
      if (!e->second.verified) label += " " + e->second.status;
      if (e->second.hypotheses > 1) label += ", " + std::to_string(e->second.hypotheses) + " hyp.";
      scene.robots.push_back(
          {e->second.pose, kEstimateColor, label, "estimated footprint", kEstimateDash});
      if (const std::optional<Eigen::Vector3d>& sigma = e->second.sigma) {
        Eigen::Matrix2d covariance;
        covariance << sigma->x() * sigma->x(), e->second.cov_xy, e->second.cov_xy,
            sigma->y() * sigma->y();
        SceneEllipse ellipse =
            position_ellipse(e->second.pose.translation(), covariance, kEllipse95);
        ellipse.color = kEstimateColor;
        ellipse.legend = "95 % position ellipse of the estimate";
        scene.ellipses.push_back(ellipse);
      }
    } else if (scan && scan->true_pose) {
      scene.robots.back().label = "scan " + std::to_string(s);
    }
    if (const auto h = hypotheses.find(s); h != hypotheses.end()) {
      for (const HypothesisRow& row : h->second) {
        if (row.covariance) {
          SceneEllipse ellipse = position_ellipse(
              row.pose.translation(), row.covariance->topLeftCorner<2, 2>(), kEllipse95);
          ellipse.color = kHypothesisColor;
          ellipse.dash = "4 2";
          ellipse.legend = "95 % position ellipse of a hypothesis";
          scene.ellipses.push_back(ellipse);
        }
        for (size_t b = 0; b < std::size(kShareBins); ++b) {
          if (row.share < kShareBins[b].min_share && b + 1 < std::size(kShareBins)) continue;
          hypothesis_markers[b].points.push_back(row.pose.translation());
          hypothesis_markers[b].headings_rad.push_back(row.pose.theta);
          break;
        }
      }
    }
    if (scan && with_points.count(s) > 0) {
      const std::optional<Pose2> placed =
          e != estimates.end() ? std::optional<Pose2>(e->second.pose) : scan->true_pose;
      if (placed) {
        for (const Eigen::Vector2f& p : select_wall_points(scan->scan, config.beams)) {
          scene.scan_points.push_back(*placed * p.cast<double>());
        }
        scene.scan_legend = e != estimates.end() ? "scan endpoints (at the estimate)"
                                                 : "scan endpoints (at the true pose)";
      }
    }
  }

  scene.markers.insert(scene.markers.end(), hypothesis_markers.begin(), hypothesis_markers.end());

  if (options.swarm) {
    const size_t s = chosen.empty() ? 0 : *chosen.begin();
    LocalizerConfig swarm_config = config;
    swarm_config.record_swarm = true;
    swarm_config.alm.enabled = false;  // one plain run on this scan
    Result<std::unique_ptr<Localizer>> localizer = make_localizer(*map, swarm_config);
    if (!localizer.ok()) throw CommandError(localizer.error());
    const LocalizationResult result = (*localizer)->process(log->scans[s].scan, Pose2());
    scene.swarm = result.swarm;
    scene.swarm_legend = "final swarm, one plain run on scan " + std::to_string(s);
    if (estimates.empty() && result.has_pose) {
      scene.robots.push_back({result.pose, kEstimateColor, "scan " + std::to_string(s),
                              "estimate of that run", kEstimateDash});
    }
  }

  if (!estimates.empty()) {
    scene.notes.push_back(std::to_string(verified_count) + " of " + std::to_string(scan_count) +
                          " scans LOCALIZED");
  }
  if (!errors.empty()) {
    const ErrorSummary s = summarize_errors(errors, std::vector<int>(errors.size(), 0));
    char buffer[160];
    std::snprintf(buffer, sizeof buffer, "verified vs truth: mean %.2f cm, max %.2f cm",
                  s.mean_translation_cm, s.max_translation_cm);
    scene.notes.emplace_back(buffer);
  }
  char radius[64];
  std::snprintf(radius, sizeof radius, "footprint radius %.2f m", options.robot_radius_m);
  if (!scene.robots.empty()) scene.notes.emplace_back(radius);

  Result<std::string> svg = render_scene_svg(scene);
  if (!svg.ok()) throw CommandError(svg.error());
  std::string bytes = std::move(*svg);
  if (options.png) {
    Result<std::string> png = svg_to_png(bytes, options.png_scale);
    if (!png.ok()) throw CommandError("--png: " + png.error());
    bytes = std::move(*png);
  }
  std::ofstream out(out_path, std::ios::binary);
  out << bytes;
  if (!out) throw CommandError(out_path + ": cannot write");
  std::printf("wrote %s\n", out_path.c_str());
}

}  // namespace

void add_render_command(CLI::App& app) {
  auto options = std::make_shared<RenderOptions>();
  CLI::App* command = app.add_subcommand(
      "render", "Draw a run on its map (true and estimated path, footprints, scans) as SVG or PNG");
  command->add_option("--map", options->map_path, "Map YAML (wall map or map_server grid)")
      ->required()
      ->check(CLI::ExistingFile);
  command->add_option("--log", options->log_path, "CARMEN log of the run (TRUEPOS = true path)")
      ->check(CLI::ExistingFile);
  command->add_option("--traj", options->traj_path, "Estimated path from a TUM trajectory")
      ->check(CLI::ExistingFile);
  command
      ->add_option("--report", options->report_path,
                   "Estimated path from a run report CSV (status, covariance); the "
                   "hypotheses of the chosen scans from R.hypotheses.csv beside it")
      ->check(CLI::ExistingFile);
  command
      ->add_option("--scans", options->scans,
                   "Scans (0-based) to draw footprints and endpoints at, e.g. 0,5,9")
      ->delimiter(',');
  command->add_option("--scan", options->scan, "One scan to draw (same as --scans N)");
  command->add_option("--stride", options->stride, "A footprint every N scans")
      ->check(CLI::PositiveNumber);
  command->add_option("--robot-radius", options->robot_radius_m, "Footprint radius, m")
      ->check(CLI::PositiveNumber);
  command->add_flag("--swarm", options->swarm,
                    "Run the optimizer on the (first) chosen scan and draw its final particles");
  command->add_option("--title", options->title, "Figure title (default: map and log names)");
  command->add_flag("--png", options->png,
                    "Write a PNG (the SVG rasterized with librsvg) instead of the SVG");
  command->add_option("--png-scale", options->png_scale, "PNG pixels per SVG pixel (with --png)")
      ->check(CLI::PositiveNumber);
  command->add_option("--out", options->out_path,
                      "Output file (default render.svg, or render.png with --png)");
  add_config_options(*command, options->config);
  command->callback([options] { run_render(*options); });
}

}  // namespace psoloc
