// Section 3.3.5: an obstacle the map does not have in front of the robot at every
// M-pose (minor, medium, major; 0.5, 1.5, 3 m), with the paper's plain Eq. (3)
// (paper_preset, truncate 0) against the robust truncated fitness (default_preset).

#include <string>
#include <vector>

#include "core/eval/localization_metrics.h"
#include "tools/lab/paper/bench_context.h"
#include "tools/lab/paper/bench_runs.h"
#include "tools/psoloc/run/progress.h"

namespace psoloc {

void run_obstacles(const BenchContext& context, ReportWriter& report) {
  struct Case {
    ObstacleKind kind;
    double distance_m;
  };
  std::vector<Case> cases = {{ObstacleKind::kNone, 0.0}};
  const std::vector<ObstacleKind> kinds =
      context.options.quick ? std::vector<ObstacleKind>{ObstacleKind::kMedium}
                            : std::vector<ObstacleKind>{ObstacleKind::kMinor, ObstacleKind::kMedium,
                                                        ObstacleKind::kMajor};
  const std::vector<double> distances =
      context.options.quick ? std::vector<double>{0.5, 3.0} : std::vector<double>{0.5, 1.5, 3.0};
  for (const ObstacleKind k : kinds) {
    for (const double d : distances) cases.push_back({k, d});
  }
  report.heading(2, "6. Obstacles (section 3.3.5)");
  report.paragraph(
      "An obstacle missing from the map stands on the robot's heading line at every M-pose "
      "(core/sim/obstacles.h). pcL 1 %, pcc 1 %, " +
      std::to_string(context.seeds) +
      " seeds. The paper reports this experiment in words only (no numbers), so there is no "
      "paper column; the verdict compares each row with the same preset's obstacle-free row. "
      "fitness.truncate_m is shown per preset (0 = the paper's plain Eq. 3).");
  ReportTable table{"obstacles", {"obstacle", "distance m"}, {}};
  for (const BenchPreset& p : context.presets) {
    for (const char* h :
         {"truncate m", "mean error cm", "mean |dw| deg", "traps", "Q_e", "vs no obstacle"}) {
      table.headers.push_back(p.label + ": " + h);
    }
  }
  Progress progress("obstacles", cases.size() * context.presets.size() * context.seeds,
                    context.options.progress);
  std::vector<double> baseline(context.presets.size(), 0.0);
  for (size_t c = 0; c < cases.size(); ++c) {
    const Case& item = cases[c];
    std::vector<std::string> row = {obstacle_kind_name(item.kind), item.kind == ObstacleKind::kNone
                                                                       ? "-"
                                                                       : fixed(item.distance_m, 1)};
    for (size_t k = 0; k < context.presets.size(); ++k) {
      const LocalizerConfig& base = context.presets[k].config;
      std::vector<PoseError> errors;
      std::vector<int> repeats;
      for (int s = 0; s < context.seeds; ++s) {
        SimulationConfig sim;
        sim.pcl_percent = 1.0;
        sim.pcc_percent = 1.0;
        sim.obstacle = item.kind;
        if (item.kind != ObstacleKind::kNone) sim.obstacle_distance_m = item.distance_m;
        // The same noise for every obstacle case: only the obstacle changes.
        sim.seed = context.trial_seed(6, 0, static_cast<uint64_t>(s));
        LocalizerConfig config = base;
        config.seed = sim.seed + 41;
        Result<PathRunOutcome> run = run_path(config, sim);
        progress.tick();
        if (!run.ok()) continue;
        errors.insert(errors.end(), run->errors.begin(), run->errors.end());
        repeats.insert(repeats.end(), run->repeats.begin(), run->repeats.end());
      }
      const ErrorSummary s = summarize_errors(errors, repeats);
      if (c == 0) baseline[k] = s.quality_qe;
      std::string verdict = "baseline";
      if (c > 0) {
        verdict = s.quality_qe <= baseline[k] + 0.25
                      ? "no extra error (Q_e within 0.25)"
                      : "worse by " + fixed(s.quality_qe - baseline[k], 2) + " Q_e";
      }
      row.insert(row.end(), {fixed(base.fitness.truncate_m, 2), fixed(s.mean_translation_cm, 2),
                             fixed(s.mean_dtheta_deg, 2),
                             std::to_string(s.traps) + "/" + std::to_string(s.count),
                             fixed(s.quality_qe, 2), verdict});
    }
    table.rows.push_back(row);
  }
  progress.finish();
  report.table(table);
}

}  // namespace psoloc
