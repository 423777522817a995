// The configuration a user gets without flags (default_preset()) on the simulator's
// worlds with repeated structure (core/sim/worlds): a LOCALIZED pose is never
// wrong, the symmetric rectangle stays unverified, and where the path sees
// something unique the default localizes after it (issue 10).

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <string>

#include "core/geometry/angle.h"
#include "core/io/carmen_log.h"
#include "core/localize/localizer_config.h"
#include "core/localize/make_localizer.h"
#include "core/sim/lidar_layout.h"
#include "core/sim/simulation.h"
#include "core/sim/worlds/worlds.h"

namespace psoloc {
namespace {

// Issue 10's simulation tolerance for a wrong verified pose.
constexpr double kWrongTranslationM = 0.15;
constexpr double kWrongRotationRad = 0.2617993877991494;  // 15 deg
constexpr int kSeeds = 3;

struct WorldRun {
  int verified = 0;
  int wrong = 0;
  int after_unique = 0;  // scans from the first unique observation on
  int verified_after_unique = 0;
  std::string first_wrong;  // "scan i: error" of the first wrong one
};

WorldRun run_world(const World& world, const std::string& sensor, double noise_percent,
                   uint64_t seed) {
  WorldRun out;
  const Result<LidarLayout> layout = lidar_layout_by_name(sensor);
  EXPECT_TRUE(layout.ok()) << layout.error();
  if (!layout.ok()) return out;
  SimulationConfig sim;
  sim.workspace = world.map;
  sim.layout = *layout;
  sim.path = world_path_steps(world);
  sim.pcl_percent = noise_percent;
  sim.seed = seed;
  const Result<SimulationResult> made = run_simulation(sim);
  EXPECT_TRUE(made.ok()) << made.error();
  if (!made.ok()) return out;
  LocalizerConfig config = default_preset();
  config.seed = seed;
  Result<std::unique_ptr<Localizer>> localizer = make_localizer(Map(world.map), config);
  EXPECT_TRUE(localizer.ok()) << localizer.error();
  if (!localizer.ok()) return out;
  const std::optional<size_t> unique_from = first_unique_step(world, *layout);
  const CarmenLog& log = made->log;
  const std::vector<Pose2> deltas = odometry_deltas(log);
  for (size_t i = 0; i < log.scans.size(); ++i) {
    const LocalizationResult r =
        (*localizer)->process(log.scans[i].scan, i == 0 ? Pose2() : deltas[i]);
    const bool after_unique = unique_from.has_value() && i >= *unique_from;
    out.after_unique += after_unique ? 1 : 0;
    if (r.status != LocalizationStatus::kLocalized || !r.has_pose) continue;
    ++out.verified;
    out.verified_after_unique += after_unique ? 1 : 0;
    const Pose2& truth = *log.scans[i].true_pose;
    const double dt = std::hypot(r.pose.x - truth.x, r.pose.y - truth.y);
    const double dr = std::abs(angle_diff(r.pose.theta, truth.theta));
    if (dt > kWrongTranslationM || dr > kWrongRotationRad) {
      if (out.wrong == 0) {
        out.first_wrong = "scan " + std::to_string(i) + ": " + std::to_string(dt) + " m, " +
                          std::to_string(rad_to_deg(dr)) + " deg";
      }
      ++out.wrong;
    }
  }
  return out;
}

// Every world with repeated structure, both sensors of issue 10, several seeds.
class DefaultOnRepeatedStructure
    : public ::testing::TestWithParam<std::tuple<std::string, std::string>> {};

TEST_P(DefaultOnRepeatedStructure, NeverVerifiesAWrongPose) {
  const auto& [world_name, sensor] = GetParam();
  const Result<World> world = world_by_name(world_name);
  ASSERT_TRUE(world.ok()) << world.error();
  const Result<LidarLayout> layout = lidar_layout_by_name(sensor);
  ASSERT_TRUE(layout.ok()) << layout.error();
  const bool can_disambiguate = first_unique_step(*world, *layout).has_value();
  WorldRun total;
  for (int s = 0; s < kSeeds; ++s) {
    const uint64_t seed = 101 + static_cast<uint64_t>(s);
    const WorldRun run = run_world(*world, sensor, 1.0, seed);
    EXPECT_EQ(run.wrong, 0) << world_name << " / " << sensor << " seed " << seed << ": "
                            << run.wrong << " wrong of " << run.verified << " verified, first "
                            << run.first_wrong;
    total.verified += run.verified;
    total.after_unique += run.after_unique;
    total.verified_after_unique += run.verified_after_unique;
  }
  if (can_disambiguate) {
    // Once the path has seen what tells the places apart, the default must commit:
    // honest but never localized would satisfy "never wrong" trivially.
    EXPECT_GT(total.verified_after_unique, 0)
        << world_name << " / " << sensor << ": nothing verified in " << total.after_unique
        << " scans after the first unique observation";
  } else {
    // A twin that never differs: LOCALIZED would be a pick between look-alikes.
    EXPECT_EQ(total.verified, 0) << world_name << " / " << sensor;
  }
}

INSTANTIATE_TEST_SUITE_P(Worlds, DefaultOnRepeatedStructure,
                         ::testing::Combine(::testing::Values("twin_rectangle", "twin_alcoves",
                                                              "door_corridor", "office"),
                                            ::testing::Values("pepper", "single270")),
                         [](const auto& param_info) {
                           return std::get<0>(param_info.param) + "_" +
                                  std::get<1>(param_info.param);
                         });

}  // namespace
}  // namespace psoloc
