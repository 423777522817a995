// Fig. 12: fitness against iteration for a trapped and a correct plain PSO run at
// P1 (ALM off, 160 iterations as in the paper's section 4), and both outcomes drawn.

#include <optional>
#include <string>
#include <vector>

#include "tools/lab/paper/bench_context.h"
#include "tools/lab/paper/bench_runs.h"
#include "tools/psoloc/render/line_plot.h"
#include "tools/psoloc/render/scene.h"
#include "tools/psoloc/run/progress.h"

namespace psoloc {

void run_convergence(const BenchContext& context, ReportWriter& report) {
  constexpr int kIterations = 160;
  const int max_trials = context.options.quick ? 12 : 60;
  report.heading(2, "7. Convergence at P1 (Fig. 12)");
  report.paragraph(
      "Plain runs (ALM off, " + std::to_string(kIterations) +
      " iterations) at P1 with each preset's optimizer, seeded one after another until one "
      "trapped and one correct run are found (at most " +
      std::to_string(max_trials) +
      " runs). The paper's two runs ended at fitness 0.132 and 0.136 (its local optimum "
      "scored lower); its fitness scale is its own, so compare the shape, not the level.");
  ReportTable table{"convergence",
                    {"preset", "run", "seed", "error cm", "|dw| deg", "final fitness m",
                     "paper final fitness m", "runs tried", "trapped of tried"},
                    {}};
  Progress progress("fig 12", context.presets.size(), context.options.progress);
  for (const BenchPreset& preset : context.presets) {
    LocalizerConfig config = preset.config;
    config.alm.enabled = false;
    config.record_swarm = true;
    config.optimizer.stopping.max_iterations = kIterations;
    std::optional<TrialOutcome> trapped;
    std::optional<TrialOutcome> correct;
    uint64_t trapped_seed = 0;
    uint64_t correct_seed = 0;
    int tried = 0;
    int trapped_count = 0;
    for (int t = 0; t < max_trials && (!trapped || !correct); ++t) {
      const uint64_t seed = context.trial_seed(7, 0, static_cast<uint64_t>(t));
      Result<TrialOutcome> trial = run_p1_trial(config, seed);
      if (!trial.ok() || !trial->has_pose) continue;
      ++tried;
      if (trial->trapped) ++trapped_count;
      if (trial->trapped && !trapped) {
        trapped = *trial;
        trapped_seed = seed;
      } else if (!trial->trapped && !correct) {
        correct = *trial;
        correct_seed = seed;
      }
    }
    progress.tick();
    LinePlot plot;
    plot.title = "Fitness vs iteration at P1, " + preset.name + " preset (ALM off)";
    plot.x_label = "iteration";
    plot.y_label = "best fitness (Eq. 3), m";
    plot.log_y = true;
    const std::pair<const char*, const std::optional<TrialOutcome>*> runs[] = {
        {"trapped", &trapped}, {"correct", &correct}};
    for (const auto& [name, outcome] : runs) {
      const bool is_trapped = std::string(name) == "trapped";
      if (!outcome->has_value()) {
        table.rows.push_back(
            {preset.name, name, "-", "n/a", "n/a", "n/a",
             context.paper_cell(
                 is_trapped ? "fig12.final_fitness_low_m" : "fig12.final_fitness_high_m", 3),
             std::to_string(tried), std::to_string(trapped_count)});
        continue;
      }
      const TrialOutcome& o = **outcome;
      table.rows.push_back(
          {preset.name, name, std::to_string(is_trapped ? trapped_seed : correct_seed),
           fixed(100.0 * o.error.translation_m(), 2), fixed(rad_to_deg(o.error.dtheta_rad), 2),
           fixed(o.fitness, 4),
           context.paper_cell(
               is_trapped ? "fig12.final_fitness_low_m" : "fig12.final_fitness_high_m", 3),
           std::to_string(tried), std::to_string(trapped_count)});
      plot.series.push_back(
          {std::string(name) + " run (" + fixed(100.0 * o.error.translation_m(), 1) + " cm off)",
           is_trapped ? kEstimateColor : kTruthColor, o.convergence});
      Scene scene;
      scene.map = bundled_workspace();
      scene.title = std::string("P1, ") + name + " run, " + preset.name +
                    " preset: truth (green), estimate (red), final swarm (blue)";
      scene.robots = {{bundled_trap_pose(), kTruthColor, "P1"}, {o.estimate, kEstimateColor, ""}};
      scene.swarm = o.swarm;
      for (const Eigen::Vector2f& p : o.scan_points) {
        scene.scan_points.push_back(o.estimate * p.cast<double>());
      }
      Result<std::string> svg = render_scene_svg(scene);
      if (svg.ok()) {
        report.figure("fig12_" + preset.name + "_" + name + ".svg",
                      std::string("P1, ") + name + " run (" + preset.name + " preset)", *svg);
      }
    }
    report.figure("fig12_convergence_" + preset.name + ".svg", plot.title,
                  render_line_plot_svg(plot));
  }
  progress.finish();
  report.table(table);
}

}  // namespace psoloc
