#include "tools/lab/walls/walls_bench.h"

#include <chrono>
#include <cmath>
#include <fstream>

#include "core/config/config_presets.h"
#include "core/eval/localization_metrics.h"
#include "core/eval/trajectory_eval.h"
#include "core/geometry/angle.h"
#include "core/io/carmen_log.h"
#include "core/io/log_posed_scans.h"
#include "core/localize/make_localizer.h"
#include "core/mapping/wall_map_from_scans.h"
#include "tools/lab/report/machine_load.h"
#include "tools/psoloc/run/log_run.h"

namespace psoloc {
namespace {

// Raw FLASER timestamps match the reference table's to the microsecond.
constexpr double kTimestampToleranceS = 1e-5;

std::string corrected_name(const std::string& log) {
  if (log == "fr079") return "freiburg-079";
  if (log == "mit-csail") return "csail";
  return log;
}

Result<WallsRun> localize(const std::string& log_name, const std::string& kind, const Map& map,
                          const CarmenLog& raw, const Trajectory& reference) {
  Result<LocalizerConfig> config = preset_config("default");
  if (!config.ok()) return make_error(config.error());
  Result<std::unique_ptr<Localizer>> localizer = make_localizer(map, *config);
  if (!localizer.ok()) return make_error(log_name + " " + kind + ": " + localizer.error());
  const auto start = std::clock();
  const LogRun run = run_log(**localizer, raw);
  const double cpu_ms = 1e3 * static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
  WallsRun out;
  out.log = log_name;
  out.map_kind = kind;
  out.scans = run.outcomes.size();
  out.cpu_ms_per_scan = cpu_ms / static_cast<double>(std::max<size_t>(out.scans, 1));
  double sum = 0.0;
  for (const ScanOutcome& o : run.outcomes) {
    // What the TUM output holds: LOCALIZED with a pose (anchors included).
    if (o.result.status != LocalizationStatus::kLocalized || !o.result.has_pose) continue;
    ++out.verified;
    const std::optional<Pose2> truth = find_pose(reference, o.timestamp_s, kTimestampToleranceS);
    if (!truth) continue;
    ++out.judged;
    const PoseError error = pose_error(o.result.pose, *truth);
    sum += error.translation_m();
    out.max_error_m = std::max(out.max_error_m, error.translation_m());
    out.max_error_rad = std::max(out.max_error_rad, error.dtheta_rad);
    out.wrong += !within_tolerance(error, kReferenceTolerance);
  }
  out.mean_error_m = out.judged > 0 ? sum / static_cast<double>(out.judged) : 0.0;
  return out;
}

Result<WallsLogResult> run_log_pair(const WallsBenchOptions& options, const std::string& name) {
  const std::filesystem::path corrected =
      options.data_dir / "stachniss_gfs_corrected" / (corrected_name(name) + "-corrected.log.gz");
  const std::filesystem::path raw_path =
      options.data_dir / "kuemmerle_slam_benchmark" / (name + ".clf.xz");
  const std::filesystem::path reference_path =
      options.data_dir / "reference_poses" / (name + ".gfs_reference.txt");
  Result<CarmenLog> corrected_log = read_carmen_log(corrected);
  if (!corrected_log.ok()) return make_error(corrected_log.error());
  const std::vector<PosedScan> posed = posed_scans(*corrected_log);
  // Exactly what `psoloc map build [--walls]` does with its defaults.
  Result<WallMapBuild> build =
      build_wall_map_from_scans(posed, LineExtractionConfig{}, OccupancyMappingConfig{});
  if (!build.ok()) return make_error(corrected.string() + ": " + build.error());
  CarmenReadOptions read;
  read.max_scans = options.max_scans;
  Result<CarmenLog> raw = read_carmen_log(raw_path, read);
  if (!raw.ok()) return make_error(raw.error());
  Result<Trajectory> reference = read_reference_poses(reference_path);
  if (!reference.ok()) return make_error(reference.error());

  WallsLogResult result;
  result.log = name;
  result.wall_count = build->map.walls().size();
  result.fitness = build->fitness;
  Result<WallsRun> grid = localize(name, "grid", Map(build->grid), *raw, *reference);
  if (!grid.ok()) return make_error(grid.error());
  result.grid = *grid;
  Result<WallsRun> walls = localize(name, "walls", Map(build->map), *raw, *reference);
  if (!walls.ok()) return make_error(walls.error());
  result.walls = *walls;
  return result;
}

bool localizes(const WallsLogResult& r) {
  return r.walls.judged > 0 && r.walls.wrong == 0 &&
         r.walls.mean_error_m <= 2.0 * r.grid.mean_error_m;
}

// The requirement: a wall map that the command calls fit localizes its log
// (0 wrong verified, error <= 2x the grid's); one that does not is refused.
std::string outcome(const WallsLogResult& r) {
  if (r.fitness.fit && !localizes(r)) {
    return "NOT met: called fit, but " + std::to_string(r.walls.wrong) +
           " wrong verified (grid: " + std::to_string(r.grid.wrong) + ")";
  }
  if (r.fitness.fit) return "met: fit, and it localizes";
  return localizes(r) ? "NOT met: refused, but it localizes"
                      : "met: refused, and it does not localize";
}

bool meets_target(const WallsLogResult& r) { return r.fitness.fit == localizes(r); }

std::string row(const WallsRun& run) {
  char text[256];
  std::snprintf(text, sizeof text,
                "| %s | %s | %zu | %zu (%.1f %%) | %zu | %zu | %.2f | %.2f | %.1f | %.2f |",
                run.log.c_str(), run.map_kind.c_str(), run.scans, run.verified,
                100.0 * static_cast<double>(run.verified) /
                    static_cast<double>(std::max<size_t>(run.scans, 1)),
                run.judged, run.wrong, 100.0 * run.mean_error_m, 100.0 * run.max_error_m,
                rad_to_deg(run.max_error_rad), run.cpu_ms_per_scan);
  return text;
}

Status write_report(const WallsBenchOptions& options, const WallsBenchSummary& summary,
                    double wall_s) {
  std::ofstream out(summary.report_path);
  if (!out) return make_error(summary.report_path.string() + ": cannot open for writing");
  out << "# Wall maps built from data vs grids from the same log (issue 10 item 6)\n\n";
  out << "Command: `" << options.command_line << "` (one run, " << std::lround(wall_s)
      << " s wall)  \n";
  out << machine_load_line("at the end: ") << "\n\n";
  out << "Each log: `psoloc map build` and `psoloc map build --walls` (defaults) on its "
         "GMapping-corrected log, then the raw benchmark log localized against each map with "
         "the default configuration (no preset, seed 1), from no initial pose. Scored on the "
         "verified (LOCALIZED) scans that have a reference pose (reference_poses/); wrong = "
         "more than 0.5 m or 10 deg off. Target: walls mean error <= 2x the grid's, 0 wrong "
         "verified; otherwise the command's fitness check refuses the map (exit 1). The "
         "outcome column checks the check: a map it calls fit must localize, one it "
         "refuses must not.\n\n";
  out << "| log | map | scans | verified | judged | wrong | mean err cm | max err cm | "
         "max err deg | CPU ms/scan |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (const WallsLogResult& r : summary.logs) out << row(r.grid) << "\n" << row(r.walls) << "\n";
  out << "\n| log | walls | walls/grid mean error | fitness check | outcome "
         "|\n|---|---|---|---|---|\n";
  for (const WallsLogResult& r : summary.logs) {
    char text[256];
    std::snprintf(text, sizeof text, "| %s | %zu | %.2f | %s | %s |\n", r.log.c_str(), r.wall_count,
                  r.grid.mean_error_m > 0.0 ? r.walls.mean_error_m / r.grid.mean_error_m : 0.0,
                  r.fitness.fit ? "fit" : "UNFIT", outcome(r).c_str());
    out << text;
  }
  out << "\nThe fitness check `map build --walls` printed for each log:\n\n";
  for (const WallsLogResult& r : summary.logs) {
    out << "- " << r.log << ": " << describe(r.fitness) << "\n";
  }
  out << "\nVerdict: "
      << (summary.target_met ? "target met on every log"
                             : "target NOT met on every log (see the rows)")
      << ".\n";
  if (!out) return make_error(summary.report_path.string() + ": write failed");
  return Status::Ok();
}

}  // namespace

Result<WallsBenchSummary> run_walls_bench(const WallsBenchOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::string> logs = options.logs;
  if (logs.empty()) logs = {"intel", "aces", "mit-csail", "fr079"};
  std::error_code ec;
  std::filesystem::create_directories(options.out_dir, ec);
  if (ec) return make_error(options.out_dir.string() + ": cannot create: " + ec.message());
  WallsBenchSummary summary;
  summary.report_path = options.out_dir / "walls.md";
  summary.target_met = true;
  for (const std::string& name : logs) {
    if (options.progress)
      std::fprintf(options.progress, "%s: building maps, localizing ...\n", name.c_str());
    Result<WallsLogResult> r = run_log_pair(options, name);
    if (!r.ok()) return make_error(r.error());
    if (options.progress) {
      std::fprintf(options.progress, "  %s\n  %s\n  %s\n", row(r->grid).c_str(),
                   row(r->walls).c_str(), describe(r->fitness).c_str());
      std::fflush(options.progress);
    }
    summary.target_met = summary.target_met && meets_target(*r);
    summary.logs.push_back(std::move(r).value());
  }
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (Status s = write_report(options, summary, wall_s); !s.ok()) return make_error(s.error());
  return summary;
}

}  // namespace psoloc
