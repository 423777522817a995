// Table 5: PSO, GA and GEO without ALM (one plain run) and with ALM (Algorithm 4
// pairs) at the trap-prone pose P1: how often each ends in a local minimum.

#include <algorithm>
#include <string>
#include <vector>

#include "tools/lab/paper/bench_context.h"
#include "tools/lab/paper/bench_runs.h"
#include "tools/lab/report/verdict.h"
#include "tools/psoloc/run/progress.h"

namespace psoloc {

namespace {

bool has_twin_gate(const LocalizerConfig& config) { return config.alm.pair_fitness_gate_m > 0.0; }

}  // namespace

void run_optimizer_comparison(BenchContext& context, ReportWriter& report) {
  struct Variant {
    const char* label;
    const char* key;
    OptimizerKind kind;
    bool alm;
  };
  const std::vector<Variant> variants = {
      {"PSO", "pso", OptimizerKind::kPso, false},
      {"GA", "ga", OptimizerKind::kGa, false},
      {"GEO", "geo", OptimizerKind::kGeo, false},
      {"PSO-ALM", "pso_alm", OptimizerKind::kPso, true},
      {"GA-ALM", "ga_alm", OptimizerKind::kGa, true},
      {"GEO-ALM", "geo_alm", OptimizerKind::kGeo, true},
  };
  const int trials = context.options.quick ? context.seeds : 2 * context.seeds;
  report.heading(2, "5. Optimizers with and without ALM at P1 (Table 5)");
  report.paragraph(
      "A trial is trapped (LM) when P1's estimate is > 15 cm or > 15 deg off. Without ALM a "
      "trial is one plain optimizer run on P1's scan; with ALM it is an Algorithm 4 pair as in "
      "Table 2 (unverified = the reruns hit the cap and the best unverified estimate is "
      "scored). " +
      std::to_string(trials) + " trials per row (the paper: 10 real-lab trials at M5). pcL " +
      fixed(kP1LidarPercent, 0) + " %, pcc " + fixed(kP1CornerPercent, 0) +
      " %. Best = the trial with the smallest translation error. Times are CPU s per trial, "
      "min-max; the paper's are Python wall times including a 0.18 s scan transfer. Where a "
      "preset has the twin gate (alm.pair_fitness_gate_m), the last column reruns the same "
      "ALM trials without it (no gate, no pooling, Table 1's 20 repeats): a pair whose two "
      "scans both land on P1's half-turn twin agrees with the odometry exactly, and only the "
      "fitness can reject it.");
  ReportTable table{
      "table5_optimizers", {"OA", "paper LM %", "paper best dx/dy/dw", "paper t_o s"}, {}};
  for (const BenchPreset& p : context.presets) {
    for (const char* h : {"LM %", "unverified", "best |dx| cm / |dy| cm / |dw| deg",
                          "CPU s min-max", "vs paper (LM %)"}) {
      table.headers.push_back(p.label + ": " + h);
    }
    if (has_twin_gate(p.config)) table.headers.push_back(p.label + ": LM % without twin gate");
  }
  Progress progress("table 5", variants.size() * context.presets.size() * trials,
                    context.options.progress);
  for (size_t v = 0; v < variants.size(); ++v) {
    const Variant& variant = variants[v];
    const std::string key = std::string("table5.") + variant.key;
    std::vector<std::string> row = {variant.label, context.paper_cell(key + ".lm_percent", 1),
                                    context.paper_cell(key + ".best_dx_cm", 0) + " / " +
                                        context.paper_cell(key + ".best_dy_cm", 0) + " / " +
                                        context.paper_cell(key + ".best_dw_deg", 1),
                                    context.paper_cell(key + ".time_min_s", 1) + "-" +
                                        context.paper_cell(key + ".time_max_s", 1)};
    SummaryRow summary{10 + static_cast<int>(v),
                       std::string("Table 5: ") + variant.label + " local minima at P1 (LM %)",
                       context.paper_cell(key + ".lm_percent", 1),
                       {},
                       {}};
    for (const BenchPreset& preset : context.presets) {
      LocalizerConfig config = preset.config;
      config.optimizer.kind = variant.kind;
      config.alm.enabled = variant.alm;
      int trapped = 0;
      int trapped_verified = 0;
      int unverified = 0;
      std::vector<double> cpu;
      std::optional<PoseError> best;
      for (int t = 0; t < trials; ++t) {
        Result<TrialOutcome> trial =
            run_p1_trial(config, context.trial_seed(5, 0, static_cast<uint64_t>(t)));
        progress.tick();
        if (!trial.ok()) continue;
        if (trial->trapped) ++trapped;
        if (trial->trapped && trial->verified) ++trapped_verified;
        if (!trial->verified) ++unverified;
        cpu.push_back(trial->cpu_s);
        if (trial->has_pose && (!best || trial->error.translation_m() < best->translation_m())) {
          best = trial->error;
        }
      }
      const double lm = 100.0 * trapped / std::max(1, trials);
      const Spread t = spread(cpu);
      const double paper_lm = context.paper(key + ".lm_percent");
      // One trial's share is the finest step a rate over `trials` can take; at most
      // 10 points (one of the paper's 10 trials), so a run of few trials cannot call
      // 100 % "reproduced" against 0 %.
      const double tolerance =
          reproduction_tolerance(paper_lm, std::min(10.0, 100.0 / std::max(1, trials)));
      std::string cause;
      if (lm > paper_lm && variant.alm && trapped_verified > 0) {
        cause = "the ALM check verified " + std::to_string(trapped_verified) + " of the " +
                std::to_string(trapped) + " trapped trials (a wrong pose passed)";
      } else if (lm < paper_lm) {
        cause = difference_cause(lm, paper_lm, trapped, trials);
      }
      const std::string verdict = reproduction_verdict(lm, paper_lm, tolerance, 1, cause);
      row.insert(row.end(),
                 {fixed(lm, 1), std::to_string(unverified),
                  best ? fixed(100.0 * best->dx_m, 2) + " / " + fixed(100.0 * best->dy_m, 2) +
                             " / " + fixed(rad_to_deg(best->dtheta_rad), 2)
                       : "n/a",
                  fixed(t.min, 3) + "-" + fixed(t.max, 3), verdict});
      summary.values.push_back(fixed(lm, 1) + " (" + std::to_string(trapped) + "/" +
                               std::to_string(trials) + " trials)");
      summary.verdicts.push_back(verdict);
      if (has_twin_gate(preset.config)) {
        // The same trials with the gate and pooling off and Table 1's 20 repeats:
        // what the gate buys, measured in this run.
        std::string cell = "-";
        if (variant.alm) {
          LocalizerConfig ungated = config;
          ungated.alm.pair_fitness_gate_m = 0.0;
          ungated.alm.pool_hypotheses = false;
          ungated.alm.max_repeats = AlmConfig{}.max_repeats;
          int trapped_ungated = 0;
          for (int u = 0; u < trials; ++u) {
            Result<TrialOutcome> trial =
                run_p1_trial(ungated, context.trial_seed(5, 0, static_cast<uint64_t>(u)));
            if (!trial.ok() || trial->trapped) ++trapped_ungated;
          }
          cell = fixed(100.0 * trapped_ungated / std::max(1, trials), 1);
        }
        row.push_back(cell);
      }
    }
    table.rows.push_back(row);
    // The summary keeps PSO and PSO-ALM (the paper's method and its baseline).
    if (variant.kind == OptimizerKind::kPso) context.summary.push_back(summary);
  }
  progress.finish();
  report.table(table);
}

}  // namespace psoloc
