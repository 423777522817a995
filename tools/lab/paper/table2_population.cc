// Table 2: population NP x iterations Ni at P1, Q_eP1 of Eq. (7) over the trials
// and the CPU time per trial (an ALM pair, Algorithm 4, with its reruns).

#include <algorithm>
#include <string>
#include <vector>

#include "core/eval/localization_metrics.h"
#include "tools/lab/paper/bench_context.h"
#include "tools/lab/paper/bench_runs.h"
#include "tools/lab/report/verdict.h"
#include "tools/psoloc/run/progress.h"

namespace psoloc {

void run_population_sweep(BenchContext& context, ReportWriter& report) {
  std::vector<int> populations = {70, 50, 30};
  std::vector<int> iterations = {20, 40, 60, 80, 100, 120, 140, 160};
  if (context.options.quick) {
    populations = {70, 30};
    iterations = {20, 100};
  }
  report.heading(2, "2. Population and iterations at P1 (Table 2, Eq. 7)");
  report.paragraph(
      "Each trial localizes P1 with ALM: a pair of scans, P1 and P1 * (0.3 m, 0, 10 deg) with "
      "the exact odometry (Algorithm 4); P1's estimate is the pair's verified anchor (or, when "
      "the reruns are capped, the unverified one). Simulated with pcL " +
      fixed(kP1LidarPercent, 0) + " % and pcc " + fixed(kP1CornerPercent, 0) + " %, " +
      std::to_string(context.seeds) +
      " trials per row. Q_eP1 = (mean |dx| [cm] + mean |dy| [cm] + mean |dw| [deg] + mean "
      "repeated) / 4. CPU s = mean CPU time per trial (both scans and all reruns).");
  ReportTable table{"table2_population", {"NP", "Ni", "paper repeated", "paper Q_eP1"}, {}};
  for (const BenchPreset& p : context.presets) {
    for (const char* h : {"|dx| cm / |dy| cm / |dw| deg", "repeated", "Q_eP1", "traps",
                          "CPU s/trial", "vs paper"}) {
      table.headers.push_back(p.label + ": " + h);
    }
  }
  Progress progress("table 2",
                    populations.size() * iterations.size() * context.presets.size() *
                        static_cast<size_t>(context.seeds),
                    context.options.progress);
  // For the summary: the mean over the rows, psoloc's (per preset) and the paper's.
  std::vector<double> qe_sum(context.presets.size(), 0.0);
  std::vector<int> trapped_sum(context.presets.size(), 0);
  std::vector<int> trials_sum(context.presets.size(), 0);
  double paper_sum = 0.0;
  int rows = 0;
  for (size_t a = 0; a < populations.size(); ++a) {
    for (size_t b = 0; b < iterations.size(); ++b) {
      const int np = populations[a];
      const int ni = iterations[b];
      const std::string key = "table2.np" + std::to_string(np) + ".ni" + std::to_string(ni);
      std::vector<std::string> row = {std::to_string(np), std::to_string(ni),
                                      context.paper_cell(key + ".repeated", 2),
                                      context.paper_cell(key + ".qe", 2)};
      const double paper_qe = context.paper(key + ".qe");
      paper_sum += paper_qe;
      ++rows;
      for (size_t k = 0; k < context.presets.size(); ++k) {
        const BenchPreset& preset = context.presets[k];
        LocalizerConfig config = preset.config;
        config.optimizer.pso.population = np;
        config.optimizer.stopping.max_iterations = ni;
        std::vector<PoseError> errors;
        std::vector<int> repeats;
        std::vector<double> cpu;
        for (int t = 0; t < context.seeds; ++t) {
          // The same P1 scans for every NP x Ni row: only the optimizer changes.
          Result<TrialOutcome> trial =
              run_p1_trial(config, context.trial_seed(2, 0, static_cast<uint64_t>(t)));
          progress.tick();
          if (!trial.ok() || !trial->has_pose) continue;
          errors.push_back(trial->error);
          repeats.push_back(trial->repeats);
          cpu.push_back(trial->cpu_s);
        }
        const ErrorSummary s = summarize_errors(errors, repeats);
        qe_sum[k] += s.quality_qe;
        trapped_sum[k] += s.traps;
        trials_sum[k] += context.seeds;
        row.insert(row.end(),
                   {fixed(s.mean_dx_cm, 2) + " / " + fixed(s.mean_dy_cm, 2) + " / " +
                        fixed(s.mean_dtheta_deg, 2),
                    fixed(s.mean_repeats, 2), fixed(s.quality_qe, 2),
                    std::to_string(s.traps) + "/" + std::to_string(context.seeds),
                    fixed(spread(cpu).mean, 3),
                    reproduction_verdict(
                        s.quality_qe, paper_qe, reproduction_tolerance(paper_qe, 0.0), 2,
                        difference_cause(s.quality_qe, paper_qe, s.traps, context.seeds))});
      }
      table.rows.push_back(row);
    }
  }
  progress.finish();
  report.table(table);
  SummaryRow summary{
      20,
      "Table 2: Q_eP1 (Eq. 7) at P1, mean over the " + std::to_string(rows) + " NP x Ni rows",
      fixed(paper_sum / std::max(1, rows), 2),
      {},
      {}};
  const double paper_mean = paper_sum / std::max(1, rows);
  for (size_t k = 0; k < context.presets.size(); ++k) {
    const double mean = qe_sum[k] / std::max(1, rows);
    summary.values.push_back(fixed(mean, 2) + " (" + std::to_string(trapped_sum[k]) + "/" +
                             std::to_string(trials_sum[k]) + " trials trapped)");
    summary.verdicts.push_back(
        reproduction_verdict(mean, paper_mean, reproduction_tolerance(paper_mean, 0.0), 2,
                             difference_cause(mean, paper_mean, trapped_sum[k], trials_sum[k])));
  }
  context.summary.push_back(summary);
}

}  // namespace psoloc
