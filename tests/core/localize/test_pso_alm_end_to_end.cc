// End to end on the bundled workspace: simulate the paper's path, localize it
// with PSO-ALM, and check the accuracy and trap targets.

#include <gtest/gtest.h>

#include "core/eval/localization_metrics.h"
#include "core/localize/make_localizer.h"
#include "core/sim/simulation.h"

namespace psoloc {
namespace {

struct PathErrors {
  std::vector<PoseError> errors;
  std::vector<int> repeats;
  int unverified = 0;
};

PathErrors localize_path(const LocalizerConfig& config, uint64_t seed, double pcl, double pcc) {
  SimulationConfig sim;
  sim.seed = seed;
  sim.pcl_percent = pcl;
  sim.pcc_percent = pcc;
  auto simulated = run_simulation(sim);
  EXPECT_TRUE(simulated.ok()) << simulated.error();
  LocalizerConfig seeded = config;
  seeded.seed = seed * 7919 + 1;
  auto localizer = std::move(make_localizer(bundled_workspace(), seeded)).value();
  const CarmenLog& log = simulated->log;
  const auto deltas = odometry_deltas(log);
  PathErrors out;
  for (size_t i = 0; i < log.scans.size(); ++i) {
    const LocalizationResult r = localizer->process(log.scans[i].scan, deltas[i]);
    if (r.anchor) {
      for (const LogScan& earlier : log.scans) {
        if (earlier.timestamp_s != r.anchor->timestamp_s) continue;
        out.errors.push_back(pose_error(r.anchor->pose, *earlier.true_pose));
        out.repeats.push_back(0);
      }
    }
    if (r.status == LocalizationStatus::kUnverified) ++out.unverified;
    if (r.status != LocalizationStatus::kLocalized) continue;
    out.errors.push_back(pose_error(r.pose, *log.scans[i].true_pose));
    out.repeats.push_back(r.repeats);
  }
  return out;
}

// psoloc's Algorithm 4 PSO-ALM on the paper's room (room_preset(), the default
// until issue 10: the bundled room has no look-alike, so a verified pair is right
// there; the default's global machinery is tested on repeated structure in
// test_default_on_repeated_structure.cc). The paper-faithful preset is measured,
// not pinned, by `psoloc bench paper` (docs/results/paper.md).
TEST(PsoAlmEndToEnd, TwentySeedsAtOnePercentHaveZeroTraps) {
  int traps = 0;
  int poses = 0;
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    const PathErrors path = localize_path(room_preset(), seed, 1.0, 0.0);
    const ErrorSummary s = summarize_errors(path.errors, path.repeats);
    traps += s.traps;
    poses += s.count;
  }
  EXPECT_EQ(traps, 0);
  EXPECT_EQ(poses, 20 * 7) << "every M-pose gets a verified pose";
}

TEST(PsoAlmEndToEnd, RoomPresetMeetsTheAccuracyTarget) {
  // Target from the issue: mean <= 2 cm and <= 1 deg at pcL 1 %, pcc 0.
  std::vector<PoseError> all;
  std::vector<int> repeats;
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    const PathErrors path = localize_path(room_preset(), seed, 1.0, 0.0);
    all.insert(all.end(), path.errors.begin(), path.errors.end());
    repeats.insert(repeats.end(), path.repeats.begin(), path.repeats.end());
  }
  const ErrorSummary s = summarize_errors(all, repeats);
  EXPECT_LE(s.mean_translation_cm, 2.0);
  EXPECT_LE(s.mean_dtheta_deg, 1.0);
}

}  // namespace
}  // namespace psoloc
