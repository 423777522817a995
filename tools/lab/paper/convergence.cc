// Fig. 12: fitness against iteration for a trapped and a correct plain PSO run at
// P1 (ALM off, at most 160 iterations as in the paper's section 4), and both
// outcomes drawn. The text reports what the runs did: the iterations actually run
// (a preset with a stall rule stops early) and whether the trap scored lower, as
// in the paper, or higher.

#include <optional>
#include <string>
#include <vector>

#include "tools/lab/paper/bench_context.h"
#include "tools/lab/paper/bench_runs.h"
#include "tools/psoloc/render/line_plot.h"
#include "tools/psoloc/render/scene.h"
#include "tools/psoloc/run/progress.h"

namespace psoloc {

namespace {

// Sec. 4: the paper's runs last 160 iterations.
constexpr int kIterations = 160;

std::string early_stop_rule(const LocalizerConfig& config) {
  const StoppingCriteria& s = config.optimizer.stopping;
  if (s.stall_iterations <= 0) return "no early stop";
  return "early stop after " + std::to_string(s.stall_iterations) +
         " iterations that improve the best fitness by less than " + fixed(s.stall_tolerance, 4) +
         " m";
}

}  // namespace

void run_convergence(BenchContext& context, ReportWriter& report) {
  const int max_trials = context.options.quick ? 12 : 60;
  const double paper_trapped = context.paper("fig12.final_fitness_low_m");
  const double paper_correct = context.paper("fig12.final_fitness_high_m");
  report.heading(2, "7. Convergence at P1 (Fig. 12)");
  report.paragraph(
      "Plain runs (ALM off, at most " + std::to_string(kIterations) +
      " iterations) at P1 with each preset's optimizer, seeded one after another until one "
      "trapped and one correct run are found (at most " +
      std::to_string(max_trials) + " runs). The paper's trapped run ended at fitness " +
      fixed(paper_trapped, 3) + " and its correct one at " + fixed(paper_correct, 3) +
      ": its local optimum scored " + (paper_trapped < paper_correct ? "lower" : "higher") +
      ", which is why a fitness threshold cannot reject it and ALM is needed. Its fitness "
      "scale is its own (and the default preset's fitness is truncated), so compare the "
      "order of the two runs, not the level.");
  ReportTable table{"convergence",
                    {"preset", "run", "seed", "error cm", "|dw| deg", "final fitness m",
                     "iterations run", "paper final fitness m", "runs tried", "trapped of tried"},
                    {}};
  SummaryRow summary{70,
                     "Fig. 12: the trapped run ends at a lower fitness than the correct one",
                     "yes (" + fixed(paper_trapped, 3) + " vs " + fixed(paper_correct, 3) + ")",
                     {},
                     {}};
  std::string followed;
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
    plot.title = "Best fitness per iteration at P1, " + preset.name + " preset (ALM off)";
    plot.x_label = "iteration [index]";
    plot.y_label = "best fitness [m] (log scale)";
    plot.log_y = true;
    plot.width_px = 760.0;
    const std::pair<const char*, const std::optional<TrialOutcome>*> runs[] = {
        {"trapped", &trapped}, {"correct", &correct}};
    for (const auto& [name, outcome] : runs) {
      const bool is_trapped = std::string(name) == "trapped";
      const std::string paper_cell = fixed(is_trapped ? paper_trapped : paper_correct, 3);
      if (!outcome->has_value()) {
        table.rows.push_back({preset.name, name, "-", "n/a", "n/a", "n/a", "n/a", paper_cell,
                              std::to_string(tried), std::to_string(trapped_count)});
        continue;
      }
      const TrialOutcome& o = **outcome;
      const size_t iterations = o.convergence.size();
      table.rows.push_back(
          {preset.name, name, std::to_string(is_trapped ? trapped_seed : correct_seed),
           fixed(100.0 * o.error.translation_m(), 2), fixed(rad_to_deg(o.error.dtheta_rad), 2),
           fixed(o.fitness, 4), std::to_string(iterations), paper_cell, std::to_string(tried),
           std::to_string(trapped_count)});
      plot.series.push_back({std::string(name) + " run (" +
                                 fixed(100.0 * o.error.translation_m(), 1) + " cm off, " +
                                 std::to_string(iterations) + " it.)",
                             is_trapped ? kEstimateColor : kTruthColor, o.convergence,
                             std::string(is_trapped ? kEstimateDash : kTruthDash)});
      Scene scene;
      scene.map = bundled_workspace();
      scene.title = std::string("P1, ") + name + " run, " + preset.name + " preset (ALM off)";
      scene.robots = {{bundled_trap_pose(), kTruthColor, "P1", "true pose P1", kTruthDash},
                      {o.estimate, kEstimateColor, "", "estimate", kEstimateDash}};
      scene.swarm = o.swarm;
      for (const Eigen::Vector2f& p : o.scan_points) {
        scene.scan_points.push_back(o.estimate * p.cast<double>());
      }
      scene.scan_legend = "scan endpoints (at the estimate)";
      scene.notes = {"error " + fixed(100.0 * o.error.translation_m(), 1) + " cm, " +
                         fixed(rad_to_deg(o.error.dtheta_rad), 1) + " deg",
                     "final fitness " + fixed(o.fitness, 4) + " m"};
      Result<std::string> svg = render_scene_svg(scene);
      if (svg.ok()) {
        report.figure("fig12_" + preset.name + "_" + name + ".svg",
                      std::string("P1, ") + name + " run (" + preset.name + " preset)", *svg);
      }
    }
    plot.notes = {early_stop_rule(config), "of at most " + std::to_string(kIterations)};
    report.figure("fig12_convergence_" + preset.name + ".svg", plot.title,
                  render_line_plot_svg(plot));

    // What the runs did, in words from the numbers.
    followed += "**" + preset.name + " preset** (" + early_stop_rule(config) + "): ";
    if (trapped && correct) {
      const bool trap_lower = trapped->fitness < correct->fitness;
      followed += "the trapped run ran " + std::to_string(trapped->convergence.size()) +
                  " iterations and ended at " + fixed(trapped->fitness, 4) +
                  " m, the correct one ran " + std::to_string(correct->convergence.size()) +
                  " and ended at " + fixed(correct->fitness, 4) + " m: the trap scored " +
                  (trap_lower ? "lower" : "higher") + ". ";
      summary.values.push_back(std::string(trap_lower ? "yes" : "no") + " (" +
                               fixed(trapped->fitness, 4) + " vs " + fixed(correct->fitness, 4) +
                               ")");
      const bool paper_lower = paper_trapped < paper_correct;
      summary.verdicts.push_back(
          trap_lower == paper_lower
              ? std::string("reproduced (the trap scores ") + (trap_lower ? "lower" : "higher") +
                    " here too)"
              : std::string("differs because the trap scores ") +
                    (trap_lower ? "lower" : "higher") +
                    " here: in psoloc's reconstructed room the fitness alone tells this trap "
                    "from the true pose, while the paper's lab trap looked better than the "
                    "truth");
    } else {
      followed += std::string("no ") + (trapped ? "correct" : "trapped") + " run in " +
                  std::to_string(tried) + " tries. ";
      summary.values.push_back(std::string("no ") + (trapped ? "correct" : "trapped") + " run in " +
                               std::to_string(tried) + " tries");
      summary.verdicts.push_back("no comparison");
    }
  }
  progress.finish();
  report.table(table);
  report.paragraph(followed);
  context.summary.push_back(summary);
}

}  // namespace psoloc
