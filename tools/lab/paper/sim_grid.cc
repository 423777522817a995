// Figs. 6-10 and the section 3.2 sanity checks: M1..M7 under every pcL x pcc of
// {1, 5, 10} %, Q_e of Eq. (6) per seed, then mean and spread over the seeds.

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/eval/localization_metrics.h"
#include "tools/lab/paper/bench_context.h"
#include "tools/lab/paper/bench_runs.h"
#include "tools/lab/report/verdict.h"
#include "tools/psoloc/render/scene.h"
#include "tools/psoloc/run/progress.h"

namespace psoloc {

namespace {

struct Cell {
  double pcl = 0.0;
  double pcc = 0.0;
};

std::string cell_key(const Cell& c) {
  return "sim.qe.pcl" + fixed(c.pcl, 0) + "_pcc" + fixed(c.pcc, 0);
}

struct Explanation {
  std::string cause;  // one line for the verdict; empty when the data name none
  std::string text;   // the paragraph with the numbers
};

// Why a cell's Q_e (Eq. 6) is above the paper's, from the run's own numbers: how
// much of the pooled Q_e the trapped poses and the repeats carry, and how far off
// the trapped poses are (a wrong basin is metres off; a biased fit of the
// corner-perturbed room is centimetres to decimetres off).
Explanation explain_difference(const Cell& cell, const std::string& preset,
                               const std::vector<PoseError>& errors,
                               const std::vector<int>& repeats) {
  if (errors.empty()) return {};
  double total_share = 0.0;
  double trapped_share = 0.0;
  double repeat_share = 0.0;
  double trapped_cm = 0.0;
  double trapped_deg = 0.0;
  double max_trapped_cm = 0.0;
  int trapped = 0;
  for (size_t i = 0; i < errors.size(); ++i) {
    const PoseError& e = errors[i];
    const double sum = 100.0 * e.dx_m + 100.0 * e.dy_m + rad_to_deg(e.dtheta_rad);
    repeat_share += repeats[i];
    total_share += sum + repeats[i];
    if (!is_trapped(e)) continue;
    ++trapped;
    trapped_share += sum + repeats[i];
    trapped_cm += 100.0 * e.translation_m();
    trapped_deg += rad_to_deg(e.dtheta_rad);
    max_trapped_cm = std::max(max_trapped_cm, 100.0 * e.translation_m());
  }
  const double n = 4.0 * static_cast<double>(errors.size());
  const WallMap walls = bundled_workspace();
  const auto [lo, hi] = walls.bounds();
  const double max_coord = std::max({std::abs(lo.x()), std::abs(lo.y()), hi.x(), hi.y()});
  Explanation out;
  out.text = preset + " at pcL " + fixed(cell.pcl, 0) + " % / pcc " + fixed(cell.pcc, 0) +
             " %: the repeats carry " + fixed(repeat_share / n, 2) + " of the pooled Q_e; the " +
             std::to_string(trapped) + " trapped poses (of " + std::to_string(errors.size()) +
             ") carry " + fixed(trapped_share / n, 2);
  if (trapped > 0) {
    out.text += ", and they are off by a mean " + fixed(trapped_cm / trapped, 1) + " cm (max " +
                fixed(max_trapped_cm, 1) + " cm) and " + fixed(trapped_deg / trapped, 1) + " deg";
  }
  // The cause follows from the numbers: when the trapped poses carry most of the
  // pooled Q_e the optimizer (and its check) is to blame; otherwise it is the
  // small, systematic misfit that Eq. (4) builds into every pose.
  if (trapped > 0 && trapped_share > 0.5 * total_share) {
    out.cause = std::to_string(trapped) + " of " + std::to_string(errors.size()) +
                " poses are trapped in wrong basins and carry " + fixed(trapped_share / n, 2) +
                " of Q_e";
    out.text +=
        ". Most of the difference is the trapped poses: the optimizer converged to a wrong "
        "basin and the ALM check let the estimate through or ran out of reruns, so those poses "
        "are metres off and dominate the mean.";
  } else {
    const std::string shift = fixed(cell.pcc / 100.0 * max_coord * 100.0, 0);
    out.cause = "Eq. (4) moves the corner farthest from our origin by up to " + shift +
                " cm (the paper does not say where its origin is)";
    out.text +=
        ". The trapped poses do not explain it: Eq. (4) moves each corner by up to pcc % of "
        "its own coordinates, here up to " +
        shift +
        " cm at the corner farthest from the base frame (the lower-left corner of our "
        "reconstruction; the paper does not say where its origin is), so the best fit of the "
        "perturbed room to the unperturbed map is itself off by centimetres at every pose.";
  }
  return out;
}

}  // namespace

void run_simulation_grid(BenchContext& context, ReportWriter& report) {
  std::vector<Cell> cells;
  if (context.options.quick) {
    // 1/1 too: the obstacle table's obstacle-free row is that cell.
    cells = {{1, 1}, {5, 5}, {10, 10}};
  } else {
    for (const double pcl : {1.0, 5.0, 10.0}) {
      for (const double pcc : {1.0, 5.0, 10.0}) cells.push_back({pcl, pcc});
    }
  }
  report.heading(2, "1. Simulation grid (Figs. 6-10, section 3.2, Eq. 6)");
  report.paragraph(
      "The robot visits M1..M7 in the corner-perturbed workspace (Eq. 4, pcc) with perturbed "
      "LIDAR readings (Eq. 5, pcL); exact odometry; ALM on (Algorithm 4 for the M1/M2 pair, "
      "Algorithm 5 after). Per seed: Q_e of Eq. (6) over the seven poses (an estimate that "
      "stayed UNVERIFIED after the capped reruns is still scored). Columns: mean |dx| [cm], "
      "|dy| [cm], |dw| [deg] and repeated over all poses and seeds; Q_e as mean +- std "
      "[min-max] over " +
      std::to_string(context.seeds) +
      " seeds; traps = poses > 15 cm or > 15 deg off; missing = poses with no estimate. The "
      "paper states Q_e only for 5/5 and 10/10.");

  ReportTable table{"sim_grid", {"pcL %", "pcc %", "paper Q_e"}, {}};
  for (const BenchPreset& p : context.presets) {
    for (const char* h : {"|dx| cm / |dy| cm / |dw| deg", "repeated", "Q_e mean",
                          "Q_e std [min-max]", "traps", "missing", "vs paper"}) {
      table.headers.push_back(p.label + ": " + h);
    }
  }
  std::vector<std::string> explanations;
  Progress progress("sim grid", cells.size() * context.presets.size() * context.seeds,
                    context.options.progress);
  std::vector<PathRunOutcome> figure_runs(context.presets.size());
  std::vector<std::vector<std::string>> summary_values(cells.size());
  std::vector<std::vector<std::string>> summary_verdicts(cells.size());
  for (size_t c = 0; c < cells.size(); ++c) {
    const Cell& cell = cells[c];
    const double paper_qe = context.paper(cell_key(cell));
    std::vector<std::string> row = {fixed(cell.pcl, 0), fixed(cell.pcc, 0),
                                    context.paper_cell(cell_key(cell), 2)};
    for (size_t k = 0; k < context.presets.size(); ++k) {
      std::vector<PoseError> all_errors;
      std::vector<int> all_repeats;
      std::vector<double> qe;
      int missing = 0;
      for (int s = 0; s < context.seeds; ++s) {
        const SimulationConfig sim = context.path_simulation(cell.pcl, cell.pcc, s);
        LocalizerConfig config = context.presets[k].config;
        config.seed = BenchContext::path_localizer_seed(sim);
        Result<PathRunOutcome> run = run_path(config, sim);
        progress.tick();
        if (!run.ok()) {
          report.paragraph("**ERROR** (" + context.presets[k].name + "): " + run.error());
          continue;
        }
        missing += run->missing;
        qe.push_back(summarize_errors(run->errors, run->repeats).quality_qe);
        all_errors.insert(all_errors.end(), run->errors.begin(), run->errors.end());
        all_repeats.insert(all_repeats.end(), run->repeats.begin(), run->repeats.end());
        if (s == 0 && cell.pcl == 5.0 && cell.pcc == 5.0) figure_runs[k] = *run;
      }
      const ErrorSummary total = summarize_errors(all_errors, all_repeats);
      const Spread q = spread(qe);
      const std::string label = context.presets[k].label;
      const std::string key = label + "." + cell_key(cell);
      context.measured[key] = q.mean;
      context.measured[key + ".traps"] = total.traps;
      context.measured[key + ".poses"] = total.count;
      std::string verdict = "no paper value";
      if (std::isfinite(paper_qe)) {
        const double tolerance = reproduction_tolerance(paper_qe, 0.0);
        const Explanation why = q.mean > paper_qe + tolerance
                                    ? explain_difference(cell, label, all_errors, all_repeats)
                                    : Explanation{};
        verdict = reproduction_verdict(q.mean, paper_qe, tolerance, 2, why.cause);
        if (!why.text.empty()) explanations.push_back(why.text);
        summary_values[c].push_back(fixed(q.mean, 2) + " (" + std::to_string(total.traps) + "/" +
                                    std::to_string(total.count) + " poses trapped)");
        summary_verdicts[c].push_back(verdict);
      }
      row.insert(row.end(),
                 {fixed(total.mean_dx_cm, 2) + " / " + fixed(total.mean_dy_cm, 2) + " / " +
                      fixed(total.mean_dtheta_deg, 2),
                  fixed(total.mean_repeats, 2), fixed(q.mean, 2),
                  fixed(q.stddev, 2) + " [" + fixed(q.min, 2) + "-" + fixed(q.max, 2) + "]",
                  std::to_string(total.traps) + "/" + std::to_string(total.count),
                  std::to_string(missing), verdict});
    }
    if (!summary_values[c].empty()) {
      context.summary.push_back({50 + static_cast<int>(c),
                                 "Q_e (Eq. 6), simulation, pcL " + fixed(cell.pcl, 0) +
                                     " % / pcc " + fixed(cell.pcc, 0) + " % (Sec. 3.2)",
                                 fixed(paper_qe, 2), summary_values[c], summary_verdicts[c]});
    }
    table.rows.push_back(row);
  }
  progress.finish();
  report.table(table);
  if (!explanations.empty()) {
    std::string text = "**Where psoloc's Q_e is above the paper's, and why.** ";
    for (const std::string& e : explanations) text += e + " ";
    report.paragraph(text);
  }

  for (size_t k = 0; k < context.presets.size(); ++k) {
    const PathRunOutcome& run = figure_runs[k];
    if (run.estimates.empty()) continue;
    Scene scene;
    scene.map = bundled_workspace();
    scene.title = "M1..M7 at pcL 5 %, pcc 5 %, first seed, " + context.presets[k].name +
                  " preset: true and estimated footprints";
    for (size_t i = 0; i < run.estimates.size(); ++i) {
      // Appends only: GCC 12 warns (-Wrestrict, a false positive) on "x" + str chains.
      std::string name = "M";
      name.append(std::to_string(run.pose_index[i] + 1));
      const PoseError e = pose_error(run.estimates[i], run.truths[i]);
      scene.robots.push_back({run.truths[i], kTruthColor, name, "true pose", kTruthDash});
      scene.robots.push_back({run.estimates[i], kEstimateColor, "", "estimate", kEstimateDash});
      // The errors are centimetres, too small to see at this scale: written out.
      scene.notes.push_back(name + ": " + fixed(100.0 * e.translation_m(), 1) + " cm, " +
                            fixed(rad_to_deg(e.dtheta_rad), 1) + " deg" +
                            (is_trapped(e) ? " (trapped)" : ""));
    }
    Result<std::string> svg = render_scene_svg(scene);
    if (svg.ok()) {
      report.figure("sim_grid_pcl5_pcc5_" + context.presets[k].name + ".svg",
                    "M1..M7 at pcL 5 % / pcc 5 %, " + context.presets[k].name + " preset", *svg);
    }
  }
}

}  // namespace psoloc
