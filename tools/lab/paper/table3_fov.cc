// Table 3: the field of view: the central 15, 11, 7, 5 or 3 of each laser's 4-degree
// segments (60, 44, 28, 20, 12 deg), with repeated, Q_e (Eq. 6) and the times of Eq. (8).

#include <string>
#include <vector>

#include "core/eval/localization_metrics.h"
#include "tools/lab/paper/bench_context.h"
#include "tools/lab/paper/bench_runs.h"
#include "tools/psoloc/run/progress.h"

namespace psoloc {

void run_fov_sweep(const BenchContext& context, ReportWriter& report) {
  std::vector<int> beams = {15, 11, 7, 5, 3};
  if (context.options.quick) beams = {11, 3};
  report.heading(2, "3. Field of view (Table 3, Eq. 8)");
  report.paragraph(
      "M1..M7 with ALM, pcL " + fixed(kP1LidarPercent, 0) + " %, pcc " +
      fixed(kP1CornerPercent, 0) + " %, " + std::to_string(context.seeds) +
      " seeds per row. t_o = mean CPU time per M-pose (all optimizer runs of that pose); "
      "t_e = t_o / (1 + repeated), Eq. (8) solved for the time of one measurement and run. "
      "The paper's times are MATLAB wall times.");
  ReportTable table{
      "table3_fov",
      {"FOV deg", "beams/laser", "paper t_e s", "paper repeated", "paper Q_e", "paper t_o s"},
      {}};
  for (const BenchPreset& p : context.presets) {
    for (const char* h : {"t_e s", "repeated", "Q_e", "t_o s", "traps", "vs paper (Q_e)"}) {
      table.headers.push_back(p.label + ": " + h);
    }
  }
  Progress progress("table 3", beams.size() * context.presets.size() * context.seeds,
                    context.options.progress);
  for (size_t b = 0; b < beams.size(); ++b) {
    const int fov = 4 * beams[b];
    const std::string key = "table3.fov" + std::to_string(fov);
    std::vector<std::string> row = {std::to_string(fov),
                                    std::to_string(beams[b]),
                                    context.paper_cell(key + ".te_s", 2),
                                    context.paper_cell(key + ".repeated", 2),
                                    context.paper_cell(key + ".qe", 2),
                                    context.paper_cell(key + ".to_s", 2)};
    for (const BenchPreset& preset : context.presets) {
      LocalizerConfig config = preset.config;
      config.beams.central_beams = beams[b];
      std::vector<PoseError> errors;
      std::vector<int> repeats;
      std::vector<double> qe;
      double cpu_s = 0.0;
      int poses = 0;
      for (int s = 0; s < context.seeds; ++s) {
        SimulationConfig sim;
        sim.pcl_percent = kP1LidarPercent;
        sim.pcc_percent = kP1CornerPercent;
        // The same scans for every FOV: only the beam selection changes.
        sim.seed = context.trial_seed(3, 0, static_cast<uint64_t>(s));
        config.seed = sim.seed + 29;
        Result<PathRunOutcome> run = run_path(config, sim);
        progress.tick();
        if (!run.ok()) continue;
        cpu_s += run->cpu_s;
        poses += static_cast<int>(sim.path.size());
        qe.push_back(summarize_errors(run->errors, run->repeats).quality_qe);
        errors.insert(errors.end(), run->errors.begin(), run->errors.end());
        repeats.insert(repeats.end(), run->repeats.begin(), run->repeats.end());
      }
      const ErrorSummary total = summarize_errors(errors, repeats);
      const double t_o = poses > 0 ? cpu_s / poses : 0.0;
      const double t_e = t_o / (1.0 + total.mean_repeats);
      const double mean_qe = spread(qe).mean;
      row.insert(row.end(),
                 {fixed(t_e, 4), fixed(total.mean_repeats, 2), fixed(mean_qe, 2), fixed(t_o, 4),
                  std::to_string(total.traps) + "/" + std::to_string(total.count),
                  compare_to_paper(mean_qe, context.paper(key + ".qe"))});
    }
    table.rows.push_back(row);
  }
  progress.finish();
  report.table(table);
}

}  // namespace psoloc
