// Section 3.3.5: an obstacle the map does not have in front of the robot at every
// M-pose (minor, medium, major; 0.5, 1.5, 3 m), with the paper's plain Eq. (3)
// (paper_preset, truncate 0) against the robust truncated fitness (default_preset).

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/eval/localization_metrics.h"
#include "tools/lab/paper/bench_context.h"
#include "tools/lab/paper/bench_runs.h"
#include "tools/psoloc/run/progress.h"

namespace psoloc {

namespace {

constexpr double kPcl = 1.0;
constexpr double kPcc = 1.0;
// The smallest Q_e change called a change: 0.25 is one centimetre (or degree, or
// repeat) in one of Eq. (6)'s four averaged terms.
constexpr double kNoChangeFloorQe = 0.25;

// What Sec. 3.3.5 reports, in words, as an expectation per case: minor obstacles
// cause no extra error; medium and major ones cause none from 3 m on and spoil the
// measurement at 0.5 m. It says nothing definite about 1.5 m.
enum class Expected { kNoExtraError, kExtraError, kUnstated };

Expected paper_expectation(ObstacleKind kind, double distance_m) {
  if (kind == ObstacleKind::kMinor || distance_m >= 3.0) return Expected::kNoExtraError;
  if (distance_m <= 0.5) return Expected::kExtraError;
  return Expected::kUnstated;
}

struct CaseOutcome {
  ErrorSummary summary;
  std::vector<double> qe;  // per seed
};

}  // namespace

void run_obstacles(BenchContext& context, ReportWriter& report) {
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
      "(core/sim/obstacles.h). pcL " +
      fixed(kPcl, 0) + " %, pcc " + fixed(kPcc, 0) + " %, " + std::to_string(context.seeds) +
      " seeds; every case uses the same seeds, so only the obstacle changes, and the "
      "obstacle-free row is the simulation grid's pcL 1 % / pcc 1 % cell (the same scans). "
      "The paper reports this experiment in words only, so each row is compared with the same "
      "preset's obstacle-free row: dQ_e is the mean over the seeds of the per-seed change, and "
      "a change counts when it is beyond two standard errors of those per-seed changes (at "
      "least " +
      fixed(kNoChangeFloorQe, 2) +
      "). fitness.truncate_m is shown per preset (0 = the paper's plain Eq. 3).");
  ReportTable table{"obstacles", {"obstacle", "distance m", "paper (in words)"}, {}};
  for (const BenchPreset& p : context.presets) {
    for (const char* h : {"truncate m", "mean error cm", "traps", "Q_e", "vs no obstacle"}) {
      table.headers.push_back(p.label + ": " + h);
    }
  }
  Progress progress("obstacles", cases.size() * context.presets.size() * context.seeds,
                    context.options.progress);
  std::vector<CaseOutcome> baseline(context.presets.size());
  std::vector<int> agree(context.presets.size(), 0);
  std::vector<int> stated(context.presets.size(), 0);
  std::vector<std::string> disagreements(context.presets.size());
  for (size_t c = 0; c < cases.size(); ++c) {
    const Case& item = cases[c];
    const Expected expected = item.kind == ObstacleKind::kNone
                                  ? Expected::kUnstated
                                  : paper_expectation(item.kind, item.distance_m);
    const char* paper_words = expected == Expected::kNoExtraError ? "no extra error"
                              : expected == Expected::kExtraError ? "spoiled"
                                                                  : "-";
    std::vector<std::string> row = {
        obstacle_kind_name(item.kind),
        item.kind == ObstacleKind::kNone ? "-" : fixed(item.distance_m, 1), paper_words};
    for (size_t k = 0; k < context.presets.size(); ++k) {
      const LocalizerConfig& base = context.presets[k].config;
      std::vector<PoseError> errors;
      std::vector<int> repeats;
      CaseOutcome outcome;
      for (int s = 0; s < context.seeds; ++s) {
        SimulationConfig sim = context.path_simulation(kPcl, kPcc, s);
        sim.obstacle = item.kind;
        if (item.kind != ObstacleKind::kNone) sim.obstacle_distance_m = item.distance_m;
        LocalizerConfig config = base;
        config.seed = BenchContext::path_localizer_seed(sim);
        Result<PathRunOutcome> run = run_path(config, sim);
        progress.tick();
        if (!run.ok()) {
          outcome.qe.push_back(std::nan(""));
          continue;
        }
        outcome.qe.push_back(summarize_errors(run->errors, run->repeats).quality_qe);
        errors.insert(errors.end(), run->errors.begin(), run->errors.end());
        repeats.insert(repeats.end(), run->repeats.begin(), run->repeats.end());
      }
      outcome.summary = summarize_errors(errors, repeats);
      std::string verdict = "baseline";
      if (c == 0) {
        baseline[k] = outcome;
      } else {
        std::vector<double> diffs;
        for (size_t s = 0; s < outcome.qe.size() && s < baseline[k].qe.size(); ++s) {
          const double d = outcome.qe[s] - baseline[k].qe[s];
          if (std::isfinite(d)) diffs.push_back(d);
        }
        const Spread d = spread(diffs);
        const double se = diffs.size() > 1 ? d.stddev / std::sqrt(diffs.size() - 1.0) : 0.0;
        const double tolerance = std::max(kNoChangeFloorQe, 2.0 * se);
        const std::string numbers =
            "dQ_e " + std::string(d.mean >= 0 ? "+" : "") + fixed(d.mean, 2);
        const bool changed = std::abs(d.mean) > tolerance;
        if (!changed) {
          verdict = "no significant change (" + numbers + ", within +-" + fixed(tolerance, 2) + ")";
        } else if (d.mean > 0) {
          verdict = "worse (" + numbers + ", beyond +-" + fixed(tolerance, 2) + ")";
        } else {
          verdict = "lower than without it (" + numbers + ", beyond +-" + fixed(tolerance, 2) +
                    "; traps " + std::to_string(outcome.summary.traps) + " vs " +
                    std::to_string(baseline[k].summary.traps) + " without)";
        }
        if (expected != Expected::kUnstated) {
          ++stated[k];
          const bool extra = changed && d.mean > 0;
          if (extra == (expected == Expected::kExtraError)) {
            ++agree[k];
          } else {
            disagreements[k] += std::string(disagreements[k].empty() ? "" : "; ") +
                                obstacle_kind_name(item.kind) + " at " + fixed(item.distance_m, 1) +
                                " m: " + (extra ? "extra error" : "no extra error") +
                                " where the paper's " + paper_words;
          }
        }
      }
      row.insert(
          row.end(),
          {fixed(base.fitness.truncate_m, 2), fixed(outcome.summary.mean_translation_cm, 2),
           std::to_string(outcome.summary.traps) + "/" + std::to_string(outcome.summary.count),
           fixed(outcome.summary.quality_qe, 2), verdict});
    }
    table.rows.push_back(row);
  }
  progress.finish();
  report.table(table);

  std::string same =
      "The obstacle-free row against the grid's pcL 1 % / pcc 1 % cell (Q_e, "
      "mean over the seeds):";
  for (size_t k = 0; k < context.presets.size(); ++k) {
    const std::string key = context.presets[k].label + ".sim.qe.pcl1_pcc1";
    const auto grid = context.measured.find(key);
    const double here = spread(baseline[k].qe).mean;
    same += " " + context.presets[k].label + " " + fixed(here, 2) + " here, " +
            (grid == context.measured.end() ? "not run in the grid"
                                            : fixed(grid->second, 2) + " in the grid") +
            (grid != context.measured.end() && std::abs(grid->second - here) < 1e-9
                 ? " (the same runs);"
                 : ";");
  }
  report.paragraph(same);

  SummaryRow summary{80,
                     "Obstacles (Sec. 3.3.5): minor ones and any at >= 3 m add no error, "
                     "medium and major ones at 0.5 m spoil the fix",
                     "in words",
                     {},
                     {}};
  for (size_t k = 0; k < context.presets.size(); ++k) {
    summary.values.push_back(std::to_string(agree[k]) + " of " + std::to_string(stated[k]) +
                             " cases as the paper says");
    summary.verdicts.push_back(agree[k] == stated[k]
                                   ? "reproduced (" + std::to_string(agree[k]) + " of " +
                                         std::to_string(stated[k]) + " cases agree)"
                                   : "not reproduced: " + disagreements[k]);
  }
  context.summary.push_back(summary);
}

}  // namespace psoloc
