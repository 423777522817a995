// Table 3: the field of view: the central 15, 11, 7, 5 or 3 of each laser's 4-degree
// segments (60, 44, 28, 20, 12 deg), with repeated, Q_e (Eq. 6) and the times of Eq. (8);
// then the lab's two maps of Sec. 3.3.4 at the paper's FOV of 44 deg: the handheld one
// (Table 3's FOV 44 row) and the RANSAC one, simulated with its estimated corner error.

#include <algorithm>
#include <string>
#include <vector>

#include "core/eval/localization_metrics.h"
#include "tools/lab/paper/bench_context.h"
#include "tools/lab/paper/bench_runs.h"
#include "tools/lab/report/verdict.h"
#include "tools/psoloc/run/progress.h"

namespace psoloc {

namespace {

struct FovOutcome {
  double t_e = 0.0;
  double t_o = 0.0;
  double qe = 0.0;
  ErrorSummary total;
};

// M1..M7 over the seeds with `central_beams` per laser and corner error pcc.
FovOutcome run_fov(const BenchContext& context, const LocalizerConfig& preset, int central_beams,
                   double pcc_percent, Progress& progress) {
  LocalizerConfig config = preset;
  config.beams.central_beams = central_beams;
  std::vector<PoseError> errors;
  std::vector<int> repeats;
  std::vector<double> qe;
  double cpu_s = 0.0;
  int poses = 0;
  for (int s = 0; s < context.seeds; ++s) {
    // The same scans for every FOV: only the beam selection changes.
    SimulationConfig sim = context.path_simulation(kP1LidarPercent, pcc_percent, s);
    config.seed = BenchContext::path_localizer_seed(sim);
    Result<PathRunOutcome> run = run_path(config, sim);
    progress.tick();
    if (!run.ok()) continue;
    cpu_s += run->cpu_s;
    poses += static_cast<int>(sim.path.size());
    qe.push_back(summarize_errors(run->errors, run->repeats).quality_qe);
    errors.insert(errors.end(), run->errors.begin(), run->errors.end());
    repeats.insert(repeats.end(), run->repeats.begin(), run->repeats.end());
  }
  FovOutcome out;
  out.total = summarize_errors(errors, repeats);
  out.t_o = poses > 0 ? cpu_s / poses : 0.0;
  out.t_e = out.t_o / (1.0 + out.total.mean_repeats);
  out.qe = spread(qe).mean;
  return out;
}

std::string trapped_text(const ErrorSummary& s) {
  return std::to_string(s.traps) + "/" + std::to_string(s.count) + " poses trapped";
}

}  // namespace

void run_fov_sweep(BenchContext& context, ReportWriter& report) {
  std::vector<int> beams = {15, 11, 7, 5, 3};
  if (context.options.quick) beams = {11, 3};
  // The paper's lab FOV (Sec. 3.3.4: "the most adequate FOV setting seemed to be 44 deg").
  constexpr int kLabBeams = 11;
  const double ransac_pcc = context.paper("lab.ransac.corner_error_percent");
  report.heading(2, "3. Field of view (Table 3, Eq. 8) and the lab's maps (Sec. 3.3.4)");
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
  Progress progress("table 3", (beams.size() + 1) * context.presets.size() * context.seeds,
                    context.options.progress);
  std::vector<double> qe_sum(context.presets.size(), 0.0);
  std::vector<int> trapped(context.presets.size(), 0);
  std::vector<int> poses(context.presets.size(), 0);
  double paper_sum = 0.0;
  SummaryRow handheld{62,
                      "Q_e in the lab, handheld map (Sec. 3.3.4; Table 3's FOV 44 row)",
                      context.paper_cell("lab.qe.handheld", 2),
                      {},
                      {}};
  for (size_t b = 0; b < beams.size(); ++b) {
    const int fov = 4 * beams[b];
    const std::string key = "table3.fov" + std::to_string(fov);
    const double paper_qe = context.paper(key + ".qe");
    paper_sum += paper_qe;
    std::vector<std::string> row = {std::to_string(fov),
                                    std::to_string(beams[b]),
                                    context.paper_cell(key + ".te_s", 2),
                                    context.paper_cell(key + ".repeated", 2),
                                    context.paper_cell(key + ".qe", 2),
                                    context.paper_cell(key + ".to_s", 2)};
    for (size_t k = 0; k < context.presets.size(); ++k) {
      const FovOutcome o =
          run_fov(context, context.presets[k].config, beams[b], kP1CornerPercent, progress);
      qe_sum[k] += o.qe;
      trapped[k] += o.total.traps;
      poses[k] += o.total.count;
      const std::string cause =
          difference_cause(o.qe, paper_qe, o.total.traps, o.total.count, "poses");
      row.insert(
          row.end(),
          {fixed(o.t_e, 4), fixed(o.total.mean_repeats, 2), fixed(o.qe, 2), fixed(o.t_o, 4),
           std::to_string(o.total.traps) + "/" + std::to_string(o.total.count),
           reproduction_verdict(o.qe, paper_qe, reproduction_tolerance(paper_qe, 0.0), 2, cause)});
      if (beams[b] == kLabBeams) {
        const double lab = context.paper("lab.qe.handheld");
        handheld.values.push_back(fixed(o.qe, 2) + " (" + trapped_text(o.total) + ")");
        handheld.verdicts.push_back(reproduction_verdict(
            o.qe, lab, reproduction_tolerance(lab, 0.0), 2,
            difference_cause(o.qe, lab, o.total.traps, o.total.count, "poses")));
      }
    }
    table.rows.push_back(row);
  }
  report.table(table);

  SummaryRow summary{30,
                     "Table 3: Q_e (Eq. 6) along M1..M7, mean over the " +
                         std::to_string(beams.size()) + " FOV rows",
                     fixed(paper_sum / beams.size(), 2),
                     {},
                     {}};
  const double paper_mean = paper_sum / static_cast<double>(beams.size());
  for (size_t k = 0; k < context.presets.size(); ++k) {
    const double mean = qe_sum[k] / static_cast<double>(beams.size());
    summary.values.push_back(fixed(mean, 2) + " (" + std::to_string(trapped[k]) + "/" +
                             std::to_string(poses[k]) + " poses trapped)");
    summary.verdicts.push_back(
        reproduction_verdict(mean, paper_mean, reproduction_tolerance(paper_mean, 0.0), 2,
                             difference_cause(mean, paper_mean, trapped[k], poses[k], "poses")));
  }
  context.summary.push_back(summary);
  if (!handheld.values.empty()) context.summary.push_back(handheld);

  // The RANSAC map: the paper estimates its corners' accuracy as a percentage and
  // compares that with the simulations' pcc, so it is simulated as pcc.
  const double lab_ransac = context.paper("lab.qe.ransac");
  SummaryRow ransac{63,
                    "Q_e in the lab, RANSAC map (Sec. 3.3.4), simulated as pcc " +
                        fixed(ransac_pcc, 0) + " % at FOV 44",
                    context.paper_cell("lab.qe.ransac", 2),
                    {},
                    {}};
  ReportTable lab_table{"lab_maps", {"map", "pcc %", "paper Q_e (lab)"}, {}};
  for (const BenchPreset& p : context.presets) {
    lab_table.headers.push_back(p.label + ": Q_e");
    lab_table.headers.push_back(p.label + ": traps");
    lab_table.headers.push_back(p.label + ": vs paper");
  }
  if (std::isfinite(ransac_pcc)) {
    std::vector<std::string> row = {"RANSAC corners (simulated)", fixed(ransac_pcc, 0),
                                    fixed(lab_ransac, 2)};
    for (const BenchPreset& p : context.presets) {
      const FovOutcome o = run_fov(context, p.config, kLabBeams, ransac_pcc, progress);
      const std::string verdict = reproduction_verdict(
          o.qe, lab_ransac, reproduction_tolerance(lab_ransac, 0.0), 2,
          difference_cause(o.qe, lab_ransac, o.total.traps, o.total.count, "poses"));
      row.insert(row.end(),
                 {fixed(o.qe, 2),
                  std::to_string(o.total.traps) + "/" + std::to_string(o.total.count), verdict});
      ransac.values.push_back(fixed(o.qe, 2) + " (" + trapped_text(o.total) + ")");
      ransac.verdicts.push_back(verdict);
    }
    lab_table.rows.push_back(row);
    context.summary.push_back(ransac);
    report.paragraph(
        "The lab's RANSAC map (Sec. 3.3.4): the paper estimates its corners' accuracy as " +
        fixed(ransac_pcc, 0) +
        " % and likens it to the simulations' pcc, so it is simulated here as pcc " +
        fixed(ransac_pcc, 0) + " % at FOV 44 deg (pcL " + fixed(kP1LidarPercent, 0) + " %).");
    report.table(lab_table);
  }
  progress.finish();
}

}  // namespace psoloc
