// `psoloc eval`: a TUM trajectory against reference poses (absolute errors) and
// Kümmerle relations (relative errors), matched by timestamp.

#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>
#include <string>

#include "core/eval/reference_format.h"
#include "core/eval/trajectory_eval.h"
#include "core/io/carmen_log.h"
#include "tools/psoloc/commands/commands.h"
#include "tools/psoloc/run/command_error.h"

namespace psoloc {
namespace {

struct EvalOptions {
  std::string traj_path;
  std::string reference_path;
  std::string relations_path;
  std::string log_path;
  bool align = false;
  double tolerance_s = 1e-5;  // scan times are µs-exact; intel has scans < 1 ms apart
};

void print_stats(const char* what, const ErrorStats& t, const ErrorStats& r) {
  std::printf(
      "%s: translation mean %.4f m, std %.4f m, rmse %.4f m, max %.4f m; "
      "rotation mean %.3f deg, std %.3f deg, max %.3f deg\n",
      what, t.mean, t.stddev, t.rmse, t.max, rad_to_deg(r.mean), rad_to_deg(r.stddev),
      rad_to_deg(r.max));
}

void run_eval(const EvalOptions& options) {
  if (options.reference_path.empty() && options.relations_path.empty() &&
      options.log_path.empty()) {
    throw CommandError("give --reference, --relations and/or --log");
  }
  Result<Trajectory> estimate = read_tum_trajectory(options.traj_path);
  if (!estimate.ok()) throw CommandError(estimate.error());
  std::printf("trajectory: %zu poses\n", estimate->size());
  if (!options.log_path.empty()) {
    Result<CarmenLog> log = read_carmen_log(options.log_path);
    if (!log.ok()) throw CommandError(log.error());
    std::vector<double> times;
    times.reserve(log->scans.size());
    for (const LogScan& scan : log->scans) times.push_back(scan.timestamp_s);
    const ScanCoverage c = scan_coverage(*estimate, times, options.tolerance_s);
    std::printf("scans: %zu in the log, %zu with a pose, coverage %.1f %%\n", c.scans, c.with_pose,
                100.0 * c.coverage);
  }
  if (!options.reference_path.empty()) {
    Result<ReferenceTrajectory> reference = read_reference_trajectory(options.reference_path);
    if (!reference.ok()) throw CommandError(reference.error());
    Result<AbsoluteErrors> errors =
        absolute_errors(*estimate, reference->poses, options.align, options.tolerance_s);
    if (!errors.ok()) throw CommandError(options.reference_path + ": " + errors.error());
    std::printf("reference (%s): %zu poses, %zu matched\n", to_string(reference->format),
                errors->reference, errors->matched);
    if (options.align) {
      std::printf("aligned with SE(2) least squares: x %.4f m, y %.4f m, theta %.3f deg\n",
                  errors->alignment.x, errors->alignment.y, rad_to_deg(errors->alignment.theta));
    } else {
      std::printf("not aligned: the estimate must be in the reference's frame (--align if not)\n");
    }
    print_stats("absolute", errors->translation_m, errors->rotation_rad);
  }
  if (!options.relations_path.empty()) {
    Result<std::vector<Relation>> relations = read_relations(options.relations_path);
    if (!relations.ok()) throw CommandError(relations.error());
    const RelationErrors errors = relation_errors(*estimate, *relations, options.tolerance_s);
    std::printf(
        "relations: %zu pairs, %zu evaluated, coverage %.1f %%; %zu within the trajectory's "
        "time span, coverage of those %.1f %%\n",
        errors.relations, errors.evaluated, 100.0 * errors.coverage, errors.within_span,
        100.0 * errors.span_coverage);
    if (errors.evaluated > 0) print_stats("relative", errors.translation_m, errors.rotation_rad);
  }
}

}  // namespace

void add_eval_command(CLI::App& app) {
  auto options = std::make_shared<EvalOptions>();
  CLI::App* command = app.add_subcommand(
      "eval", "Evaluate a TUM trajectory against reference poses and/or Kümmerle relations");
  command->add_option("--traj", options->traj_path, "Estimated trajectory (TUM; t = scan time)")
      ->required()
      ->check(CLI::ExistingFile);
  command
      ->add_option("--reference", options->reference_path,
                   "Reference poses: TUM, or the reference-pose table "
                   "(reference_poses/<name>.gfs_reference.txt); the format is detected")
      ->check(CLI::ExistingFile);
  command->add_option("--relations", options->relations_path, "Kümmerle <name>.relations")
      ->check(CLI::ExistingFile);
  command
      ->add_option("--log", options->log_path,
                   "The localized log: report the share of its scans with a pose")
      ->check(CLI::ExistingFile);
  command->add_flag("--align", options->align,
                    "Fit the estimate onto the reference by SE(2) least squares first");
  command->add_option("--tolerance", options->tolerance_s, "Timestamp matching tolerance, s")
      ->capture_default_str();
  command->callback([options] { run_eval(*options); });
}

}  // namespace psoloc
