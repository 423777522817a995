#include "tools/lab/paper/bench_runs.h"

#include <time.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/localize/make_localizer.h"
#include "core/scan/beam_selection.h"
#include "tools/psoloc/run/log_run.h"

namespace psoloc {

Pose2 p1_pair_motion() { return {0.3, 0.0, deg_to_rad(10.0)}; }

double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

Result<PathRunOutcome> run_path(const LocalizerConfig& config, const SimulationConfig& sim) {
  Result<SimulationResult> simulated = run_simulation(sim);
  if (!simulated.ok()) return make_error("simulation: " + simulated.error());
  Result<std::unique_ptr<Localizer>> localizer = make_localizer(Map(sim.workspace), config);
  if (!localizer.ok()) return make_error(localizer.error());
  const double start = thread_cpu_s();
  const LogRun run = run_log(**localizer, simulated->log);
  PathRunOutcome outcome;
  outcome.cpu_s = thread_cpu_s() - start;
  for (size_t k = 0; k < simulated->path_steps.size(); ++k) {
    const ScanOutcome& o = run.outcomes[simulated->path_steps[k]];
    if (!o.result.has_pose || !o.true_pose) {
      ++outcome.missing;
      continue;
    }
    outcome.errors.push_back(pose_error(o.result.pose, *o.true_pose));
    outcome.repeats.push_back(o.result.repeats);
    outcome.pose_index.push_back(static_cast<int>(k));
    outcome.estimates.push_back(o.result.pose);
    outcome.truths.push_back(*o.true_pose);
  }
  return outcome;
}

Result<TrialOutcome> run_p1_trial(const LocalizerConfig& config, uint64_t seed, double pcl_percent,
                                  double pcc_percent) {
  SimulationConfig sim;
  const Pose2 p1 = bundled_trap_pose();
  sim.path = {p1};
  if (config.alm.enabled) sim.path.push_back(p1 * p1_pair_motion());
  sim.pcl_percent = pcl_percent;
  sim.pcc_percent = pcc_percent;
  sim.seed = seed;
  Result<SimulationResult> simulated = run_simulation(sim);
  if (!simulated.ok()) return make_error("simulation: " + simulated.error());
  LocalizerConfig trial_config = config;
  trial_config.seed = seed ^ 0x5bd1e995ULL;
  Result<std::unique_ptr<Localizer>> localizer = make_localizer(Map(sim.workspace), trial_config);
  if (!localizer.ok()) return make_error(localizer.error());

  const double start = thread_cpu_s();
  const LogRun run = run_log(**localizer, simulated->log);
  TrialOutcome outcome;
  outcome.cpu_s = thread_cpu_s() - start;
  const ScanOutcome& first = run.outcomes.front();
  const LocalizationResult& last = run.outcomes.back().result;
  outcome.repeats = last.repeats;
  outcome.convergence = last.convergence;
  outcome.swarm = last.swarm;
  outcome.fitness = last.fitness;
  outcome.scan_points = select_wall_points(simulated->log.scans.front().scan, config.beams);
  outcome.verified = first.result.status == LocalizationStatus::kLocalized;
  if (first.result.has_pose) {
    outcome.has_pose = true;
    outcome.estimate = first.result.pose;
  } else if (last.has_pose) {
    // The pair was never verified: P1's best estimate is the second scan's, moved
    // back by the known motion.
    outcome.has_pose = true;
    outcome.estimate = last.pose * p1_pair_motion().inverse();
  }
  if (outcome.has_pose) {
    outcome.error = pose_error(outcome.estimate, p1);
    outcome.trapped = is_trapped(outcome.error);
  }
  return outcome;
}

// Why a P1 number (Q_eP1, LM %) differs from the paper's real-lab one, from the
// run: trapped trials when there are any and psoloc is worse; the lab when psoloc
// is better (a simulated room has none of the real lab's error sources).
std::string difference_cause(double measured, double paper, int trapped, int trials,
                             const std::string& unit) {
  if (measured > paper && trapped > 0) {
    return std::to_string(trapped) + " of " + std::to_string(trials) + " " + unit +
           " end trapped (> 15 cm or > 15 deg off)";
  }
  if (measured < paper) return "the paper's number is real-lab data and psoloc's is simulated";
  return "";
}

Spread spread(const std::vector<double>& values) {
  Spread s;
  if (values.empty()) {
    s.mean = s.stddev = s.min = s.max = std::numeric_limits<double>::quiet_NaN();
    return s;
  }
  double sum = 0.0;
  for (const double v : values) sum += v;
  s.mean = sum / static_cast<double>(values.size());
  double var = 0.0;
  for (const double v : values) var += (v - s.mean) * (v - s.mean);
  s.stddev = std::sqrt(var / static_cast<double>(values.size()));
  s.min = *std::min_element(values.begin(), values.end());
  s.max = *std::max_element(values.begin(), values.end());
  return s;
}

}  // namespace psoloc
