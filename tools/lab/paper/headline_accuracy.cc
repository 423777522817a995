// The README's headline accuracy table: M1..M7 in the bundled workspace with a
// +-1 % LIDAR error and an exact map (pcL 1 %, pcc 0), exact odometry: psoloc's
// default preset, the paper preset with ALM, and the paper preset's plain PSO
// with ALM off (`psoloc localize --no-alm`).

#include <algorithm>
#include <string>
#include <vector>

#include "core/eval/localization_metrics.h"
#include "tools/lab/paper/bench_context.h"
#include "tools/lab/paper/bench_runs.h"
#include "tools/psoloc/run/progress.h"

namespace psoloc {

void run_headline_accuracy(BenchContext& context, ReportWriter& report) {
  constexpr double kPcl = 1.0;
  constexpr double kPcc = 0.0;
  const int trials = context.options.quick ? context.seeds : 2 * context.seeds;
  struct Variant {
    std::string label;
    LocalizerConfig config;
  };
  std::vector<Variant> variants;
  for (const BenchPreset& p : context.presets) {
    variants.push_back({"PSO-ALM, " + p.name + " preset", p.config});
  }
  for (const BenchPreset& p : context.presets) {
    if (p.name != "paper") continue;
    LocalizerConfig plain = p.config;
    plain.alm.enabled = false;
    variants.push_back({"vanilla PSO, paper preset, ALM off (--no-alm)", plain});
  }
  report.heading(2, "0. Accuracy with an exact map (the README's headline table)");
  report.paragraph("M1..M7, pcL " + fixed(kPcl, 0) + " %, pcc " + fixed(kPcc, 0) + " %, " +
                   std::to_string(trials) +
                   " seeds, exact odometry; every pose with an estimate is scored (verified or "
                   "not); trapped = > 15 cm or > 15 deg off. The same scans for every row.");
  ReportTable table{"headline_accuracy",
                    {"configuration", "poses", "mean |dx| cm", "mean |dy| cm", "mean |dw| deg",
                     "trapped", "trapped %"},
                    {}};
  Progress progress("accuracy", variants.size() * static_cast<size_t>(trials),
                    context.options.progress);
  for (const Variant& v : variants) {
    std::vector<PoseError> errors;
    std::vector<int> repeats;
    int poses = 0;
    for (int s = 0; s < trials; ++s) {
      const SimulationConfig sim = context.path_simulation(kPcl, kPcc, s);
      LocalizerConfig config = v.config;
      config.seed = BenchContext::path_localizer_seed(sim);
      Result<PathRunOutcome> run = run_path(config, sim);
      progress.tick();
      poses += static_cast<int>(sim.path.size());
      if (!run.ok()) continue;
      errors.insert(errors.end(), run->errors.begin(), run->errors.end());
      repeats.insert(repeats.end(), run->repeats.begin(), run->repeats.end());
    }
    const ErrorSummary s = summarize_errors(errors, repeats);
    // A pose with no estimate at all counts as trapped: it was not found.
    const int trapped = s.traps + (poses - s.count);
    table.rows.push_back({v.label, std::to_string(poses), fixed(s.mean_dx_cm, 2),
                          fixed(s.mean_dy_cm, 2), fixed(s.mean_dtheta_deg, 2),
                          std::to_string(trapped) + " of " + std::to_string(poses),
                          fixed(100.0 * trapped / std::max(1, poses), 0)});
  }
  progress.finish();
  report.table(table);
}

}  // namespace psoloc
