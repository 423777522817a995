// Table 4: dead reckoning from M1 (the paper's odometrical baseline) against
// PSO-ALM along M1..M7, with the simulator's wheel slip and drift on.

#include <limits>
#include <string>
#include <vector>

#include "core/eval/localization_metrics.h"
#include "tools/lab/paper/bench_context.h"
#include "tools/lab/paper/bench_runs.h"
#include "tools/lab/report/verdict.h"
#include "tools/psoloc/run/progress.h"

namespace psoloc {

namespace {

// Per-pose sums of |dx| cm, |dy| cm, |dw| deg and counts.
struct PoseSums {
  std::vector<double> dx, dy, dw;
  std::vector<int> n;
  int trapped = 0;
  int total = 0;
  explicit PoseSums(size_t poses) : dx(poses), dy(poses), dw(poses), n(poses) {}
  void add(const PathRunOutcome& run) {
    for (size_t i = 0; i < run.errors.size(); ++i) {
      ++total;
      if (is_trapped(run.errors[i])) ++trapped;
      const size_t k = static_cast<size_t>(run.pose_index[i]);
      dx[k] += 100.0 * run.errors[i].dx_m;
      dy[k] += 100.0 * run.errors[i].dy_m;
      dw[k] += rad_to_deg(run.errors[i].dtheta_rad);
      ++n[k];
    }
  }
  double mean(const std::vector<double>& v, size_t k) const {
    return n[k] > 0 ? v[k] / n[k] : std::numeric_limits<double>::quiet_NaN();
  }
};

}  // namespace

void run_odometry_comparison(BenchContext& context, ReportWriter& report) {
  const size_t poses = bundled_m_poses().size();
  report.heading(2, "4. Odometry vs. PSO-ALM along M1..M7 (Table 4)");
  report.paragraph(
      "The simulated odometry has wheel slip and drift on (core/sim/odometry_noise.h), pcL " +
      fixed(kP1LidarPercent, 0) + " %, pcc " + fixed(kP1CornerPercent, 0) + " %, " +
      std::to_string(context.seeds) +
      " seeds; per-pose mean absolute errors over the seeds. Odometry = dead reckoning "
      "(OptimizerKind::kOdometry) from the true M1, as the paper recalibrates at M1; the same "
      "noisy odometry feeds the ALM check of PSO-ALM. The verdict compares |dx| + |dy| + |dw| "
      "with the paper's PSO-ALM.");
  ReportTable table{"table4_odometry",
                    {"pose", "paper odo |dx| cm", "paper odo |dy| cm", "paper odo |dw| deg",
                     "odo |dx| cm", "odo |dy| cm", "odo |dw| deg", "paper PSO-ALM |dx| cm",
                     "paper PSO-ALM |dy| cm", "paper PSO-ALM |dw| deg"},
                    {}};
  for (const BenchPreset& p : context.presets) {
    for (const char* h : {"|dx| cm", "|dy| cm", "|dw| deg", "vs paper (|dx| + |dy| + |dw|)"}) {
      table.headers.push_back(p.label + " PSO-ALM: " + h);
    }
  }
  Progress progress("table 4", (1 + context.presets.size()) * context.seeds,
                    context.options.progress);
  const auto simulation = [&](int s) {
    SimulationConfig sim;
    sim.pcl_percent = kP1LidarPercent;
    sim.pcc_percent = kP1CornerPercent;
    sim.odometry.slip = true;
    sim.odometry.drift = true;
    sim.seed = context.trial_seed(4, 0, static_cast<uint64_t>(s));
    return sim;
  };
  PoseSums odometry(poses);
  LocalizerConfig odo_config = paper_preset();
  odo_config.optimizer.kind = OptimizerKind::kOdometry;
  odo_config.initial_pose = bundled_m_poses().front();
  for (int s = 0; s < context.seeds; ++s) {
    Result<PathRunOutcome> run = run_path(odo_config, simulation(s));
    progress.tick();
    if (run.ok()) odometry.add(*run);
  }
  std::vector<PoseSums> localized(context.presets.size(), PoseSums(poses));
  for (size_t k = 0; k < context.presets.size(); ++k) {
    for (int s = 0; s < context.seeds; ++s) {
      LocalizerConfig config = context.presets[k].config;
      config.seed = context.trial_seed(4, 1, static_cast<uint64_t>(s));
      Result<PathRunOutcome> run = run_path(config, simulation(s));
      progress.tick();
      if (run.ok()) localized[k].add(*run);
    }
  }
  progress.finish();

  const auto paper = [&](const std::string& who, const std::string& pose, const char* field,
                         int decimals) {
    return context.paper_cell("table4." + who + "." + pose + "." + field, decimals);
  };
  SummaryRow summary{
      40,
      "Table 4: PSO-ALM mean |dx| + |dy| + |dw| along M1..M7 (cm + cm + deg)",
      fixed(context.paper("table4.pso_alm.avg.dx_cm") + context.paper("table4.pso_alm.avg.dy_cm") +
                context.paper("table4.pso_alm.avg.dw_deg"),
            2),
      {},
      {}};
  for (size_t row_index = 0; row_index <= poses; ++row_index) {
    const bool average = row_index == poses;
    const std::string pose = average ? "avg" : "m" + std::to_string(row_index + 1);
    std::vector<std::string> row = {average ? "Average" : "M" + std::to_string(row_index + 1),
                                    paper("odometry", pose, "dx_cm", 2),
                                    paper("odometry", pose, "dy_cm", 2),
                                    paper("odometry", pose, "dw_deg", 2)};
    const auto measured = [&](const PoseSums& sums, int field) {
      if (!average) {
        const std::vector<double>& v = field == 0 ? sums.dx : field == 1 ? sums.dy : sums.dw;
        return sums.mean(v, row_index);
      }
      double total = 0.0;
      int n = 0;
      for (size_t k = 0; k < poses; ++k) {
        const std::vector<double>& v = field == 0 ? sums.dx : field == 1 ? sums.dy : sums.dw;
        if (sums.n[k] > 0) {
          total += sums.mean(v, k);
          ++n;
        }
      }
      return n > 0 ? total / n : std::numeric_limits<double>::quiet_NaN();
    };
    for (int f = 0; f < 3; ++f) row.push_back(fixed(measured(odometry, f), 2));
    row.insert(row.end(), {paper("pso_alm", pose, "dx_cm", 2), paper("pso_alm", pose, "dy_cm", 2),
                           paper("pso_alm", pose, "dw_deg", 2)});
    const double paper_sum = context.paper("table4.pso_alm." + pose + ".dx_cm") +
                             context.paper("table4.pso_alm." + pose + ".dy_cm") +
                             context.paper("table4.pso_alm." + pose + ".dw_deg");
    for (size_t k = 0; k < localized.size(); ++k) {
      const PoseSums& sums = localized[k];
      double sum = 0.0;
      for (int f = 0; f < 3; ++f) {
        const double v = measured(sums, f);
        sum += v;
        row.push_back(fixed(v, 2));
      }
      const std::string verdict = reproduction_verdict(
          sum, paper_sum, reproduction_tolerance(paper_sum, 0.0), 2,
          difference_cause(sum, paper_sum, average ? sums.trapped : 0, sums.total, "poses"));
      row.push_back(verdict);
      if (average) {
        // Appends only: GCC 12 warns (-Wrestrict, a false positive) on "x" + str chains.
        std::string value = fixed(sum, 2);
        value.append(" (").append(std::to_string(sums.trapped)).append("/");
        value.append(std::to_string(sums.total)).append(" poses trapped)");
        summary.values.push_back(value);
        summary.verdicts.push_back(verdict);
      }
    }
    table.rows.push_back(row);
  }
  report.table(table);
  context.summary.push_back(summary);
}

}  // namespace psoloc
