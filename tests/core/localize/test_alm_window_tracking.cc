// ALM over a window (AlmConfig::window_scans) on the whole tracker: the odometry
// stalls in a turn (no motion reported for a few scans) and then reports the whole
// turn at once, as it did on mit-csail near scan 325. The track follows the scans
// through the stall as far as each one-step check allows, then takes the catch-up
// on top: every step agrees with its odometry delta within the margins, and the
// pose is tens of degrees off. With the window the pose is not LOCALIZED, and the
// track is LOCALIZED again once the window has moved past the stall. (On the
// simulator's exact scans the over-turned catch-up pose fits at ~0.24 m, so the
// fit bound, GlobalSearchConfig::max_fix_fitness_m, rejects it with or without the
// window; mit-csail's fitted at 0.144 m: test_real_log_integrity.cc.)

#include <gtest/gtest.h>

#include <cmath>

#include "core/eval/localization_metrics.h"
#include "core/geometry/angle.h"
#include "core/localize/make_localizer.h"
#include "core/sim/bundled_workspace.h"
#include "core/sim/lidar_layout.h"
#include "core/sim/lidar_simulator.h"

namespace psoloc {
namespace {

struct Outcome {
  int localized = 0;
  int wrong = 0;  // LOCALIZED more than 15 cm or 15 deg off (the simulation's bound)
};

Outcome stalled_turn(int window_scans) {
  const Pose2 start = bundled_m_poses()[0];
  LocalizerConfig config = default_preset();  // the tracker psoloc runs without flags
  config.alm.window_scans = window_scans;
  config.tracking.start_from_initial_pose = true;
  config.initial_pose = start;
  config.seed = 5;
  auto made = make_localizer(bundled_workspace(), config);
  EXPECT_TRUE(made.ok()) << made.error();
  if (!made.ok()) return {};
  Localizer& localizer = **made;
  const RayWorld world = RayWorld::from_walls(bundled_workspace());
  // Turning on the spot at 12 deg a scan, 30 scans; the odometry stalls on scans
  // 10-13 and reports their motion on scan 14.
  const Pose2 step(0.0, 0.0, deg_to_rad(12.0));
  constexpr int kScans = 30;
  constexpr int kStallFrom = 10;
  constexpr int kStallScans = 4;
  Outcome out;
  Pose2 truth = start;
  for (int i = 0; i < kScans; ++i) {
    Pose2 odometry;
    if (i > 0) {
      truth = truth * step;
      if (i < kStallFrom || i > kStallFrom + kStallScans) odometry = step;
      if (i == kStallFrom + kStallScans) {
        for (int k = 0; k <= kStallScans; ++k) odometry = odometry * step;
      }
    }
    const LocalizationResult r =
        localizer.process(simulate_scan(world, truth, pepper_lidar_layout()), odometry);
    if (r.status != LocalizationStatus::kLocalized) continue;
    ++out.localized;
    if (!within_tolerance(r.pose, truth, kSimulationTolerance)) ++out.wrong;
  }
  return out;
}

TEST(AlmWindowTracking, AStalledOdometryInATurnIsNoWrongPose) {
  const Outcome o = stalled_turn(default_preset().alm.window_scans);
  EXPECT_EQ(o.wrong, 0);
  // Before the stall and once the window has moved past it the track is LOCALIZED.
  EXPECT_GE(o.localized, 15);
}

}  // namespace
}  // namespace psoloc
