#pragma once

// The two kinds of run every experiment is made of: a simulated path (M1..M7 by
// default) through a localizer, and one localization trial at the trap-prone
// pose P1. Both measure thread CPU time, since the machine is shared.

#include <cstdint>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/eval/localization_metrics.h"
#include "core/localize/localizer_config.h"
#include "core/sim/simulation.h"

namespace psoloc {

// The perturbations of the P1 trials (Tables 2 and 5, Fig. 12): a noisy LIDAR,
// Eq. (5), and a handheld-accurate map, Eq. (4), as in the paper's lab runs.
inline constexpr double kP1LidarPercent = 5.0;
inline constexpr double kP1CornerPercent = 1.0;
// The known motion from P1 to the second pose of an ALM pair (Algorithm 4).
Pose2 p1_pair_motion();

struct PathRunOutcome {
  std::vector<PoseError> errors;  // path poses that got an estimate (verified or not)
  std::vector<int> repeats;       // same length
  std::vector<int> pose_index;    // which path pose each error belongs to
  std::vector<Pose2> estimates;   // same length
  std::vector<Pose2> truths;      // same length
  int missing = 0;                // path poses with no estimate at all
  double cpu_s = 0.0;             // thread CPU time of the whole run
};

// Simulates `sim` and localizes every scan with `config` against the
// unperturbed workspace.
Result<PathRunOutcome> run_path(const LocalizerConfig& config, const SimulationConfig& sim);

struct TrialOutcome {
  bool has_pose = false;
  bool verified = false;  // LOCALIZED (ALM accepted, or a plain run with ALM off)
  Pose2 estimate;
  PoseError error;
  bool trapped = true;  // > 15 cm or > 15 deg off (or no estimate)
  int repeats = 0;      // ALM reruns
  double cpu_s = 0.0;
  std::vector<Eigen::Vector2f> scan_points;  // P1's selected wall points, robot frame
  double fitness = 0.0;                      // Eq. (3) of the final estimate's scan
  std::vector<double> convergence;           // of the last optimizer run (record_swarm)
  std::vector<Pose2> swarm;
};

// One trial at P1: with ALM on, a pair (P1, P1 * p1_pair_motion()) with exact
// odometry, Algorithm 4, and P1's estimate is the pair's anchor; with ALM off one
// plain run on P1's scan. `seed` drives both the simulator's noise and the localizer.
Result<TrialOutcome> run_p1_trial(const LocalizerConfig& config, uint64_t seed,
                                  double pcl_percent = kP1LidarPercent,
                                  double pcc_percent = kP1CornerPercent);

// Why a number of psoloc's differs from the paper's real-lab one, in one line from
// the run: the trapped trials when there are any and psoloc is higher; the lab
// when psoloc is lower (a simulated room lacks the real lab's error sources);
// empty otherwise.
// `unit` names what was counted ("trials", "poses").
std::string difference_cause(double measured, double paper, int trapped, int trials,
                             const std::string& unit = "trials");

// CPU time of the calling thread, s.
double thread_cpu_s();

// Mean, std (population) and range of a sample.
struct Spread {
  double mean = 0.0;
  double stddev = 0.0;
  double min = 0.0;
  double max = 0.0;
};
Spread spread(const std::vector<double>& values);

}  // namespace psoloc
