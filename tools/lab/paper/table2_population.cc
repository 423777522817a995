// Table 2: population NP x iterations Ni at P1, Q_eP1 of Eq. (7) over the trials
// and the CPU time per trial (an ALM pair, Algorithm 4, with its reruns).

#include <string>
#include <vector>

#include "core/eval/localization_metrics.h"
#include "tools/lab/paper/bench_context.h"
#include "tools/lab/paper/bench_runs.h"
#include "tools/psoloc/run/progress.h"

namespace psoloc {

void run_population_sweep(const BenchContext& context, ReportWriter& report) {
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
    for (const char* h : {"|dx| cm", "|dy| cm", "|dw| deg", "repeated", "Q_eP1", "traps",
                          "CPU s/trial", "vs paper"}) {
      table.headers.push_back(p.label + ": " + h);
    }
  }
  Progress progress("table 2",
                    populations.size() * iterations.size() * context.presets.size() *
                        static_cast<size_t>(context.seeds),
                    context.options.progress);
  for (size_t a = 0; a < populations.size(); ++a) {
    for (size_t b = 0; b < iterations.size(); ++b) {
      const int np = populations[a];
      const int ni = iterations[b];
      const std::string key = "table2.np" + std::to_string(np) + ".ni" + std::to_string(ni);
      std::vector<std::string> row = {std::to_string(np), std::to_string(ni),
                                      context.paper_cell(key + ".repeated", 2),
                                      context.paper_cell(key + ".qe", 2)};
      for (const BenchPreset& preset : context.presets) {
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
        row.insert(row.end(),
                   {fixed(s.mean_dx_cm, 2), fixed(s.mean_dy_cm, 2), fixed(s.mean_dtheta_deg, 2),
                    fixed(s.mean_repeats, 2), fixed(s.quality_qe, 2),
                    std::to_string(s.traps) + "/" + std::to_string(context.seeds),
                    fixed(spread(cpu).mean, 3),
                    compare_to_paper(s.quality_qe, context.paper(key + ".qe"))});
      }
      table.rows.push_back(row);
    }
  }
  progress.finish();
  report.table(table);
}

}  // namespace psoloc
