// `psoloc render`: one scan of a log on its map as an SVG in the style of the
// paper's figures (tools/psoloc/render/scene.h): truth, estimate, the scan's wall
// points placed by the estimate and, with --swarm, a fresh run's final particles.
// --png rasterizes the same SVG (librsvg + cairo, tools/psoloc/render/png_export.h).

#include <CLI/CLI.hpp>

#include <cstdio>
#include <fstream>
#include <memory>
#include <string>

#include "core/io/carmen_log.h"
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

struct RenderOptions {
  std::string map_path;
  std::string log_path;
  std::string traj_path;
  std::string report_path;
  size_t scan = 0;
  bool swarm = false;
  bool png = false;
  double png_scale = 1.0;  // PNG pixels per SVG pixel
  std::string out_path;    // default render.svg, or render.png with --png
  ConfigOptions config;
};

void run_render(const RenderOptions& options) {
  // Fail before any work when the PNG cannot be made.
  if (options.png && !png_export_available()) throw CommandError(svg_to_png("").error());
  const std::string out_path =
      !options.out_path.empty() ? options.out_path : (options.png ? "render.png" : "render.svg");
  Result<Map> map = load_map(options.map_path);
  if (!map.ok()) throw CommandError(map.error());
  Scene scene;
  scene.map = *map;
  scene.title = std::filesystem::path(options.map_path).filename().string();

  std::optional<LogScan> scan;
  if (!options.log_path.empty()) {
    CarmenReadOptions read_options;
    read_options.max_scans = options.scan + 1;
    Result<CarmenLog> log = read_carmen_log(options.log_path, read_options);
    if (!log.ok()) throw CommandError(log.error());
    if (options.scan >= log->scans.size()) {
      throw CommandError("--scan " + std::to_string(options.scan) + ": the log has only " +
                         std::to_string(log->scans.size()) + " scans");
    }
    scan = log->scans[options.scan];
    scene.title += ", scan " + std::to_string(options.scan);
  } else if (options.swarm) {
    throw CommandError("--swarm needs --log (the scan to localize)");
  }

  std::optional<Pose2> estimate;
  if (!options.traj_path.empty()) {
    if (!scan) throw CommandError("--traj needs --log (to match the scan's timestamp)");
    Result<std::optional<Pose2>> pose = find_tum_pose(options.traj_path, scan->timestamp_s);
    if (!pose.ok()) throw CommandError(pose.error());
    estimate = *pose;
  } else if (!options.report_path.empty()) {
    Result<std::optional<Pose2>> pose = find_report_pose(options.report_path, options.scan);
    if (!pose.ok()) throw CommandError(pose.error());
    estimate = *pose;
  }

  const LocalizerConfig config = resolve_config(options.config);
  if (options.swarm) {
    LocalizerConfig swarm_config = config;
    swarm_config.record_swarm = true;
    swarm_config.alm.enabled = false;  // one plain run on this scan
    Result<std::unique_ptr<Localizer>> localizer = make_localizer(*map, swarm_config);
    if (!localizer.ok()) throw CommandError(localizer.error());
    const LocalizationResult result = (*localizer)->process(scan->scan, Pose2());
    scene.swarm = result.swarm;
    if (!estimate && result.has_pose) estimate = result.pose;
  }

  if (scan && scan->true_pose) scene.robots.push_back({*scan->true_pose, kTruthColor, "truth"});
  if (estimate) scene.robots.push_back({*estimate, kEstimateColor, "estimate"});
  if (scan) {
    const std::optional<Pose2> placed = estimate ? estimate : scan->true_pose;
    if (placed) {
      for (const Eigen::Vector2f& p : select_wall_points(scan->scan, config.beams)) {
        scene.scan_points.push_back(*placed * p.cast<double>());
      }
    }
  }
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
      "render", "Draw a map, a scan, truth and estimate (and swarm) as SVG or PNG");
  command->add_option("--map", options->map_path, "Map YAML (wall map or map_server grid)")
      ->required()
      ->check(CLI::ExistingFile);
  command->add_option("--log", options->log_path, "CARMEN log with the scan (TRUEPOS = truth)")
      ->check(CLI::ExistingFile);
  command->add_option("--traj", options->traj_path, "Estimate from a TUM trajectory")
      ->check(CLI::ExistingFile);
  command->add_option("--report", options->report_path, "Estimate from a run report CSV")
      ->check(CLI::ExistingFile);
  command->add_option("--scan", options->scan, "Scan index in the log (0-based)");
  command->add_flag("--swarm", options->swarm,
                    "Run the optimizer on the scan and draw its final particles");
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
