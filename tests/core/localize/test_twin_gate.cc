// The twin gate end to end (alm_check.h, AlmConfig::pair_fitness_gate_m): at the
// trap-prone pose P1 of the bundled workspace, GA-ALM pairs that both land on P1's
// half-turn twin agree with the odometry; the gate and the pooled minima reject
// most of them. Measured over the same simulated pairs with the gate off and on.

#include <gtest/gtest.h>

#include "core/eval/localization_metrics.h"
#include "core/io/carmen_log.h"
#include "core/localize/make_localizer.h"
#include "core/sim/simulation.h"

namespace psoloc {
namespace {

// Localizes the pair (P1, P1 * motion) at pcL 5 %, pcc 1 %; true when P1's
// verified anchor is off by more than the ALM margins (or missing).
bool p1_pair_trapped(const LocalizerConfig& config, uint64_t seed) {
  SimulationConfig sim;
  const Pose2 p1 = bundled_trap_pose();
  sim.path = {p1, p1 * Pose2(0.3, 0.0, deg_to_rad(10.0))};
  sim.pcl_percent = 5.0;
  sim.pcc_percent = 1.0;
  sim.seed = seed;
  auto simulated = run_simulation(sim);
  EXPECT_TRUE(simulated.ok()) << simulated.error();
  LocalizerConfig seeded = config;
  seeded.seed = seed * 104729 + 3;
  auto localizer = std::move(make_localizer(bundled_workspace(), seeded)).value();
  const auto deltas = odometry_deltas(simulated->log);
  std::optional<Pose2> anchor;
  for (size_t i = 0; i < simulated->log.scans.size(); ++i) {
    const LocalizationResult r = localizer->process(simulated->log.scans[i].scan, deltas[i]);
    if (r.anchor) anchor = r.anchor->pose;
  }
  return !anchor || is_trapped(pose_error(*anchor, p1));
}

TEST(TwinGate, GaAlmAtP1IsRarelyTrappedWithTheGateAndOftenWithout) {
  LocalizerConfig gated = room_preset();
  gated.optimizer.kind = OptimizerKind::kGa;
  ASSERT_GT(gated.alm.pair_fitness_gate_m, 0.0);
  LocalizerConfig ungated = gated;
  ungated.alm.pair_fitness_gate_m = 0.0;
  ungated.alm.pool_hypotheses = false;
  int trapped_gated = 0;
  int trapped_ungated = 0;
  constexpr int kTrials = 20;
  for (uint64_t seed = 1; seed <= kTrials; ++seed) {
    trapped_gated += p1_pair_trapped(gated, seed) ? 1 : 0;
    trapped_ungated += p1_pair_trapped(ungated, seed) ? 1 : 0;
  }
  // Measured: on 40 of the bench's trials 45 % trapped without, 5 % with; on these
  // 20 seeds 5 were still trapped with the gate.
  EXPECT_LE(trapped_gated, 6) << "of " << kTrials << "; without the gate " << trapped_ungated;
  EXPECT_GE(trapped_ungated, trapped_gated + 3)
      << "of " << kTrials << "; with the gate " << trapped_gated;
}

}  // namespace
}  // namespace psoloc
