// GlobalLocalizer on synthetic building-scale wall maps: it finds the pose in an
// asymmetric multi-room building, and never verifies a pose in a symmetric one.

#include "core/localize/global_localizer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/common/random.h"
#include "core/io/localizer_config_yaml.h"
#include "core/localize/make_localizer.h"
#include "core/sim/lidar_layout.h"
#include "core/sim/lidar_simulator.h"
#include "tests/support/building_maps.h"
#include "tests/support/pose_matchers.h"

namespace psoloc {
namespace {

using ::psoloc::testing::multi_room_building;
using ::psoloc::testing::PoseNear;
using ::psoloc::testing::symmetric_room;

struct Step {
  Pose2 truth;
  LocalizationResult result;
};

// Drives `path_length` steps of `step` from `start` (exact odometry) through the
// localizer, one FLASER-like scan per step.
std::vector<Step> drive(Localizer& localizer, const WallMap& map, const Pose2& start,
                        const Pose2& step, int steps) {
  const RayWorld world = RayWorld::from_walls(map);
  const LidarLayout layout = flaser180_lidar_layout();
  std::vector<Step> out;
  Pose2 pose = start;
  for (int i = 0; i < steps; ++i) {
    const Pose2 delta = i == 0 ? Pose2() : step;
    if (i > 0) pose = pose * step;
    const Scan scan = simulate_scan(world, pose, layout, 0.2 * i);
    out.push_back({pose, localizer.process(scan, delta)});
  }
  return out;
}

LocalizerConfig building_config(uint64_t seed) {
  LocalizerConfig config = default_preset();
  config.seed = seed;
  return config;
}

TEST(GlobalLocalizer, BuildingPresetMakesAGlobalLocalizer) {
  Result<std::unique_ptr<Localizer>> made =
      make_localizer(Map(multi_room_building()), building_config(1));
  ASSERT_TRUE(made.ok()) << made.error();
  EXPECT_NE(dynamic_cast<GlobalLocalizer*>(made->get()), nullptr);
}

TEST(GlobalLocalizer, TheDefaultIsTheGlobalLocalizer) {
  // One default on every map (issue 10): the multi-hypothesis machinery, not a pair.
  Result<std::unique_ptr<Localizer>> made =
      make_localizer(Map(multi_room_building()), default_preset());
  ASSERT_TRUE(made.ok()) << made.error();
  EXPECT_NE(dynamic_cast<GlobalLocalizer*>(made->get()), nullptr);
}

TEST(GlobalLocalizer, AKnownInitialPoseSkipsAcquisition) {
  // tracking.start_from_initial_pose (amcl's initial pose) with the default: the
  // first scan is tracked from the given pose, not searched for.
  const WallMap map = multi_room_building();
  const Pose2 start(3.0, 3.0, 0.2);
  LocalizerConfig config = building_config(3);
  config.tracking.start_from_initial_pose = true;
  config.initial_pose = start;
  Result<std::unique_ptr<Localizer>> made = make_localizer(Map(map), config);
  ASSERT_TRUE(made.ok()) << made.error();
  const std::vector<Step> steps = drive(**made, map, start, Pose2(0.1, 0.0, 0.01), 5);
  for (const Step& s : steps) {
    ASSERT_TRUE(s.result.has_pose);
    EXPECT_THAT(s.result.pose, PoseNear(s.truth, 0.05, 0.05));
  }
  EXPECT_TRUE(static_cast<GlobalLocalizer*>(made->get())->localized());
}

TEST(GlobalLocalizer, ATrackThatStopsExplainingTheScanIsNoPromise) {
  // Tracked at the right place, then a scan that the map does not explain (every
  // other range shortened by a fifth, as if through clutter): not LOCALIZED. Once
  // the scans fit again, it is, at the right place.
  const WallMap map = multi_room_building();
  const RayWorld world = RayWorld::from_walls(map);
  const LidarLayout layout = flaser180_lidar_layout();
  const LocalizerConfig config = building_config(5);
  Result<std::unique_ptr<Localizer>> made = make_localizer(Map(map), config);
  ASSERT_TRUE(made.ok()) << made.error();
  auto* global = static_cast<GlobalLocalizer*>(made->get());
  const Pose2 step(0.1, 0.0, 0.01);
  Pose2 truth(3.0, 3.0, 0.2);
  global->start_tracking(truth);
  constexpr int kCorrupted = 4;
  LocalizationResult r;
  for (int i = 1; i <= 20; ++i) {
    truth = truth * step;
    Scan scan = simulate_scan(world, truth, layout, 0.2 * i);
    if (i == kCorrupted) {
      for (Laser& laser : scan.lasers) {
        for (size_t k = 0; k < laser.ranges_m.size(); k += 2) laser.ranges_m[k] *= 0.8f;
      }
    }
    r = global->process(scan, step);
    if (i < kCorrupted) {
      EXPECT_EQ(r.status, LocalizationStatus::kLocalized) << "scan " << i;
    } else if (i == kCorrupted) {
      EXPECT_NE(r.status, LocalizationStatus::kLocalized) << "fit " << r.fitness;
    }
  }
  EXPECT_EQ(r.status, LocalizationStatus::kLocalized);
  EXPECT_THAT(r.pose, PoseNear(truth, 0.05, 0.05));
}

TEST(GlobalLocalizer, AFailedTrackEarnsLocalizedBackByTheFixRuleNotByItsOwnCheck) {
  // Probation: tracked right, then alm.lost_after_unverified scans the map does
  // not explain (two beams in five shortened by half, as through clutter). The
  // tracker's own check would verify the next clean scan against its re-anchored
  // pose, which says nothing about the place once a track may have slid (fr079,
  // docs/results/integrity). Here the first clean scans stay unverified until
  // searches around the track have confirmed it, and then it is LOCALIZED at the
  // right place.
  const WallMap map = multi_room_building();
  const RayWorld world = RayWorld::from_walls(map);
  const LidarLayout layout = flaser180_lidar_layout();
  const LocalizerConfig config = building_config(5);
  const int failed = config.alm.lost_after_unverified;
  Result<std::unique_ptr<Localizer>> made = make_localizer(Map(map), config);
  ASSERT_TRUE(made.ok()) << made.error();
  auto* global = static_cast<GlobalLocalizer*>(made->get());
  const Pose2 step(0.1, 0.0, 0.01);
  Pose2 truth(3.0, 3.0, 0.2);
  global->start_tracking(truth);
  constexpr int kFirstFailed = 5;
  Rng noise(7);
  int first_verified_again = 0;
  for (int i = 1; i <= 40; ++i) {
    truth = truth * step;
    Scan scan = simulate_scan(world, truth, layout, 0.2 * i);
    // +-1 % range noise: an exact scan leaves no residual to say how well it pins
    // the pose down (pose_covariance.h).
    for (Laser& laser : scan.lasers) {
      for (float& range : laser.ranges_m)
        range *= static_cast<float>(1.0 + noise.uniform(-0.01, 0.01));
    }
    const bool corrupted = i >= kFirstFailed && i < kFirstFailed + failed;
    if (corrupted) {
      for (Laser& laser : scan.lasers) {
        for (size_t k = 0; k < laser.ranges_m.size(); ++k) {
          if (k % 5 < 2) laser.ranges_m[k] *= 0.5f;
        }
      }
    }
    const LocalizationResult r = global->process(scan, step);
    if (corrupted) {
      EXPECT_NE(r.status, LocalizationStatus::kLocalized) << "scan " << i << ", fit " << r.fitness;
    }
    if (r.status != LocalizationStatus::kLocalized) continue;
    EXPECT_THAT(r.pose, PoseNear(truth, 0.05, 0.05)) << "scan " << i;
    if (i >= kFirstFailed + failed && first_verified_again == 0) first_verified_again = i;
  }
  // Not on the first clean scan (the tracker's own re-verification), but once the
  // fix rule holds: pinned down on evidence_min_scans scans, min_searches searches.
  EXPECT_GT(first_verified_again, kFirstFailed + failed) << "re-verified by its own check";
  EXPECT_GT(first_verified_again, 0) << "never LOCALIZED again";
}

TEST(GlobalLocalizer, AKidnappedTrackIsDowngradedWithinAFewScansThenFoundAgain) {
  // Failure detection with the default: tracked in one room, the robot is carried
  // to another while the odometry goes on as if nothing happened.
  const WallMap map = multi_room_building();
  const RayWorld world = RayWorld::from_walls(map);
  const LidarLayout layout = flaser180_lidar_layout();
  const LocalizerConfig config = building_config(5);
  Result<std::unique_ptr<Localizer>> made = make_localizer(Map(map), config);
  ASSERT_TRUE(made.ok()) << made.error();
  auto* global = static_cast<GlobalLocalizer*>(made->get());
  const Pose2 step(0.1, 0.0, 0.01);
  Pose2 truth(3.0, 3.0, 0.2);
  global->start_tracking(truth);
  int wrong_after_kidnap = 0;
  int right_after_kidnap = 0;
  for (int i = 1; i <= 80; ++i) {
    truth = i == 11 ? Pose2(14.0, 4.0, 1.0) : truth * step;  // kidnapped at scan 11
    const LocalizationResult r =
        global->process(simulate_scan(world, truth, layout, 0.2 * i), step);
    if (r.status != LocalizationStatus::kLocalized) continue;
    const bool right = std::hypot(r.pose.x - truth.x, r.pose.y - truth.y) < 0.15;
    if (i <= 10) {
      EXPECT_TRUE(right) << "scan " << i;
    } else if (right) {
      ++right_after_kidnap;
    } else {
      ++wrong_after_kidnap;
    }
  }
  // The track stops explaining the scans at once; a few scans at most still say
  // LOCALIZED (the check's tolerance), never an episode of tens of scans.
  EXPECT_LE(wrong_after_kidnap, config.alm.lost_after_unverified);
  EXPECT_GT(right_after_kidnap, 0) << "never found again in the other room";
}

TEST(GlobalLocalizer, FindsThePoseInAMultiRoomBuilding) {
  const WallMap map = multi_room_building();
  for (uint64_t seed : {1u, 2u}) {
    Result<std::unique_ptr<Localizer>> made = make_localizer(Map(map), building_config(seed));
    ASSERT_TRUE(made.ok()) << made.error();
    const std::vector<Step> steps =
        drive(**made, map, Pose2(3.0, 3.0, 0.2), Pose2(0.1, 0.0, 0.01), 45);
    int verified = 0;
    for (const Step& s : steps) {
      if (s.result.status != LocalizationStatus::kLocalized) continue;
      ++verified;
      // Never a verified pose off the truth.
      EXPECT_THAT(s.result.pose, PoseNear(s.truth, 0.15, 0.05)) << "seed " << seed;
      EXPECT_TRUE(s.result.has_pose);
    }
    EXPECT_GT(verified, 20) << "seed " << seed << ": no fix within 45 scans";
  }
}

// Every scan without a fix says why (fix_blockers()), and the confirming searches
// never delay a fix by a scan: a candidate ready but for them gets them on that
// scan, so "too few searches" is never the only reason left after a scan. Each
// 0.1 m step is one full observation (novelty_cell_m), so the observations block
// exactly the first evidence_min_scans - 1 scans.
TEST(GlobalLocalizer, FixBlockersSayWhyAndSearchesNeverWaitAScan) {
  const WallMap map = multi_room_building();
  const LocalizerConfig config = building_config(1);
  ASSERT_DOUBLE_EQ(config.global.novelty_cell_m, 0.1);
  Result<std::unique_ptr<Localizer>> made = make_localizer(Map(map), config);
  ASSERT_TRUE(made.ok()) << made.error();
  auto* global = dynamic_cast<GlobalLocalizer*>(made->get());
  ASSERT_NE(global, nullptr);
  const RayWorld world = RayWorld::from_walls(map);
  const LidarLayout layout = flaser180_lidar_layout();
  Pose2 pose(3.0, 3.0, 0.2);
  const Pose2 step(0.1, 0.0, 0.01);
  bool fixed = false;
  for (int i = 0; i < 45 && !fixed; ++i) {
    if (i > 0) pose = pose * step;
    const LocalizationResult r =
        global->process(simulate_scan(world, pose, layout, 0.2 * i), i == 0 ? Pose2() : step);
    if (r.status == LocalizationStatus::kLocalized) {
      fixed = true;
      EXPECT_GE(i, config.global.evidence_min_scans - 1);
      break;
    }
    const GlobalLocalizer::FixBlockers b = global->fix_blockers();
    const bool other = b.no_hypothesis || b.not_dominant || b.observations || b.not_pinned ||
                       b.fitness || b.free_space;
    EXPECT_TRUE(other || b.searches) << "scan " << i << ": no fix and no reason";
    EXPECT_TRUE(other) << "scan " << i << ": only the searches blocked the fix";
    EXPECT_EQ(b.observations, i < config.global.evidence_min_scans - 1) << "scan " << i;
  }
  EXPECT_TRUE(fixed);
}

TEST(GlobalLocalizer, NeverVerifiesAPoseInASymmetricRoom) {
  const WallMap map = symmetric_room();
  for (uint64_t seed : {1u, 2u, 3u}) {
    Result<std::unique_ptr<Localizer>> made = make_localizer(Map(map), building_config(seed));
    ASSERT_TRUE(made.ok()) << made.error();
    const std::vector<Step> steps =
        drive(**made, map, Pose2(3.0, 2.0, 0.3), Pose2(0.1, 0.0, 0.02), 50);
    bool had_guess = false;
    for (const Step& s : steps) {
      // The two 180-deg twins explain every scan equally well: verifying either
      // one would be a coin toss, so nothing may be verified.
      EXPECT_NE(s.result.status, LocalizationStatus::kLocalized)
          << "seed " << seed << ": verified (" << s.result.pose.x << ", " << s.result.pose.y << ", "
          << s.result.pose.theta << "), truth (" << s.truth.x << ", " << s.truth.y << ", "
          << s.truth.theta << ")";
      had_guess = had_guess || s.result.has_pose;
    }
    EXPECT_TRUE(had_guess) << "the search found no hypothesis at all";
  }
}

TEST(GlobalLocalizer, StartTrackingSkipsTheSearch) {
  const WallMap map = multi_room_building();
  const LocalizerConfig config = building_config(4);
  Result<std::shared_ptr<const PreparedMap>> prepared = prepare_map(Map(map), config.distance);
  ASSERT_TRUE(prepared.ok()) << prepared.error();
  Result<std::unique_ptr<GlobalLocalizer>> made = GlobalLocalizer::create(*prepared, config);
  ASSERT_TRUE(made.ok()) << made.error();
  const Pose2 start(14.0, 5.0, 1.0);
  (*made)->start_tracking(start * Pose2(0.1, 0.0, 0.0).inverse());
  const RayWorld world = RayWorld::from_walls(map);
  const Scan scan = simulate_scan(world, start, flaser180_lidar_layout());
  const LocalizationResult r = (*made)->process(scan, Pose2(0.1, 0.0, 0.0));
  EXPECT_EQ(r.status, LocalizationStatus::kLocalized);
  EXPECT_THAT(r.pose, PoseNear(start, 0.05, 0.02));
  EXPECT_TRUE((*made)->localized());
}

TEST(GlobalLocalizer, RejectsABadConfigNamingTheField) {
  LocalizerConfig config = building_config(1);
  config.global.seeds = 0;
  Result<std::unique_ptr<Localizer>> made = make_localizer(Map(multi_room_building()), config);
  ASSERT_FALSE(made.ok());
  EXPECT_THAT(made.error(), ::testing::HasSubstr("global.seeds"));
  // Factors whose int product would overflow are an error, not undefined behaviour.
  config = building_config(1);
  config.global.seed_samples = 10'000'000;
  config.global.seeds = 2'000'000;
  config.global.copies_per_seed = 2'000'000'000;
  EXPECT_FALSE(make_localizer(Map(multi_room_building()), config).ok());
  config = building_config(1);
  config.optimizer.kind = OptimizerKind::kOdometry;
  Result<std::shared_ptr<const PreparedMap>> prepared =
      prepare_map(Map(multi_room_building()), config.distance);
  ASSERT_TRUE(prepared.ok()) << prepared.error();
  EXPECT_FALSE(GlobalLocalizer::create(*prepared, config).ok());
}

TEST(GlobalLocalizer, ConfigYamlRoundTripsTheGlobalKeys) {
  Result<LocalizerConfig> parsed = parse_localizer_config(
      "preset: building\nglobal:\n  seeds: 77\n  tracker: mcl\n  novelty_cell_m: 0.25\n",
      "test.yaml", default_preset());
  ASSERT_TRUE(parsed.ok()) << parsed.error();
  EXPECT_TRUE(parsed->global.enabled);
  EXPECT_EQ(parsed->global.seeds, 77);
  EXPECT_EQ(parsed->global.tracker, GlobalTracker::kMcl);
  EXPECT_NEAR(parsed->global.novelty_cell_m, 0.25, 1e-12);
  Result<LocalizerConfig> again = parse_localizer_config(to_yaml(*parsed), "dump", paper_preset());
  ASSERT_TRUE(again.ok()) << again.error();
  EXPECT_EQ(again->global.seeds, 77);
  EXPECT_EQ(again->global.tracker, GlobalTracker::kMcl);
  Result<LocalizerConfig> bad =
      parse_localizer_config("global:\n  tracker: bogus\n", "bad.yaml", default_preset());
  ASSERT_FALSE(bad.ok());
  EXPECT_THAT(bad.error(), ::testing::HasSubstr("global.tracker"));
}

// A pose hint's covariance: sigma_m in x and y, sigma_rad in heading.
PoseCovariance hint_covariance(double sigma_m, double sigma_rad) {
  PoseCovariance c = PoseCovariance::Zero();
  c(0, 0) = c(1, 1) = sigma_m * sigma_m;
  c(2, 2) = sigma_rad * sigma_rad;
  return c;
}

// Feeds `scans` scans of a robot at `start` turning in place by `turn_rad` per scan
// (0: standing still); the truth of scan i is start turned by i * turn_rad.
std::vector<LocalizationResult> turn_in_place(Localizer& localizer, const WallMap& map,
                                              const Pose2& start, int scans, double turn_rad) {
  const RayWorld world = RayWorld::from_walls(map);
  const LidarLayout layout = flaser180_lidar_layout();
  std::vector<LocalizationResult> out;
  for (int i = 0; i < scans; ++i) {
    const Pose2 truth(start.x, start.y, start.theta + turn_rad * i);
    const Pose2 delta(0.0, 0.0, i == 0 ? 0.0 : turn_rad);
    out.push_back(localizer.process(simulate_scan(world, truth, layout, 0.2 * i), delta));
  }
  return out;
}

std::vector<LocalizationResult> stand_still(Localizer& localizer, const WallMap& map,
                                            const Pose2& truth, int scans) {
  return turn_in_place(localizer, map, truth, scans, 0.0);
}

TEST(GlobalLocalizer, ARightPoseHintIsConfirmedByTheScansOnceTheRobotTurns) {
  // A robot at rest makes one independent observation however many scans it sends
  // (observation_novelty.h), so it is never verified, hint or not: one view cannot
  // give 1000:1 over a place 0.9 m away inside the hint's region. With an operator's
  // hint near it and a turn in place (new views), the scans confirm the place.
  const WallMap map = multi_room_building();
  const Pose2 truth(14.0, 4.0, 1.0);
  const int scans = 20;
  const double turn_rad = 0.05;
  for (uint64_t seed : {1u, 2u}) {
    Result<std::unique_ptr<Localizer>> without = make_localizer(Map(map), building_config(seed));
    ASSERT_TRUE(without.ok()) << without.error();
    for (const LocalizationResult& r : stand_still(**without, map, truth, scans)) {
      EXPECT_NE(r.status, LocalizationStatus::kLocalized) << "seed " << seed;
    }

    Result<std::unique_ptr<Localizer>> made = make_localizer(Map(map), building_config(seed));
    ASSERT_TRUE(made.ok()) << made.error();
    // RViz's default 2D Pose Estimate spread (0.5 m, 15 deg), clicked 0.3 m and 6 deg off.
    const Status hinted = (*made)->set_pose_hint(Pose2(14.2, 4.2, 1.1), hint_covariance(0.5, 0.26));
    ASSERT_TRUE(hinted.ok()) << hinted.error();
    int first_fix = -1;
    const std::vector<LocalizationResult> results =
        turn_in_place(**made, map, truth, scans, turn_rad);
    for (int i = 0; i < scans; ++i) {
      if (results[static_cast<size_t>(i)].status != LocalizationStatus::kLocalized) continue;
      if (first_fix < 0) first_fix = i;
      const Pose2 now(truth.x, truth.y, truth.theta + turn_rad * i);
      EXPECT_THAT(results[static_cast<size_t>(i)].pose, PoseNear(now, 0.05, 0.02))
          << "seed " << seed << " scan " << i;
    }
    EXPECT_GE(first_fix, 0) << "seed " << seed << ": the hint was never confirmed";
  }
}

TEST(GlobalLocalizer, AWrongPoseHintGivesNoWrongFix) {
  // The hint points at another room. Standing still, nothing is verified; driving,
  // the whole-map search finds the true place and only that one is verified.
  const WallMap map = multi_room_building();
  const Pose2 start(3.0, 3.0, 0.2);
  const Pose2 wrong(14.0, 4.0, 1.0);
  for (uint64_t seed : {1u, 2u}) {
    Result<std::unique_ptr<Localizer>> made = make_localizer(Map(map), building_config(seed));
    ASSERT_TRUE(made.ok()) << made.error();
    ASSERT_TRUE((*made)->set_pose_hint(wrong, hint_covariance(0.5, 0.26)).ok());
    for (const LocalizationResult& r : stand_still(**made, map, start, 20)) {
      EXPECT_NE(r.status, LocalizationStatus::kLocalized)
          << "seed " << seed << ": verified (" << r.pose.x << ", " << r.pose.y << ")";
    }
    ASSERT_TRUE((*made)->set_pose_hint(wrong, hint_covariance(0.5, 0.26)).ok());
    int verified = 0;
    for (const Step& s : drive(**made, map, start, Pose2(0.1, 0.0, 0.01), 45)) {
      if (s.result.status != LocalizationStatus::kLocalized) continue;
      ++verified;
      EXPECT_THAT(s.result.pose, PoseNear(s.truth, 0.15, 0.05)) << "seed " << seed;
    }
    EXPECT_GT(verified, 0) << "seed " << seed << ": the true place was never found";
  }
}

TEST(GlobalLocalizer, AWrongPoseHintOnANearTwinGivesNoFix) {
  // The symmetric room with one pillar: the 180-deg twin of the robot's pose explains
  // every beam but the few on the pillar. A hint there (trusting it, as AMCL does,
  // would track the twin at a good fit) must not be verified: the true place, found
  // by the whole-map search, explains the scans better.
  WallMap map = symmetric_room();
  map.polygons.push_back({{9.0, 4.2}, {9.6, 4.2}, {9.6, 4.8}, {9.0, 4.8}});
  const Pose2 truth(8.0, 3.0, 0.6);
  const Pose2 twin(12.0 - truth.x, 6.0 - truth.y, truth.theta + M_PI);
  for (uint64_t seed : {1u, 2u}) {
    Result<std::unique_ptr<Localizer>> made = make_localizer(Map(map), building_config(seed));
    ASSERT_TRUE(made.ok()) << made.error();
    ASSERT_TRUE((*made)->set_pose_hint(twin, hint_covariance(0.3, 0.15)).ok());
    for (const LocalizationResult& r : stand_still(**made, map, truth, 20)) {
      EXPECT_FALSE(r.status == LocalizationStatus::kLocalized &&
                   std::hypot(r.pose.x - truth.x, r.pose.y - truth.y) > 0.15)
          << "seed " << seed << ": verified the twin (" << r.pose.x << ", " << r.pose.y << ")";
    }
  }
}

TEST(GlobalLocalizer, APoseHintBreaksASymmetricTieOnlyInsideItsRegion) {
  // The symmetric room: without a hint never a fix (NeverVerifiesAPoseInASymmetricRoom).
  // The operator's hint rules the 180-deg twin out, and the fix is the hinted one.
  const WallMap map = symmetric_room();
  const Pose2 start(3.0, 2.0, 0.3);
  Result<std::unique_ptr<Localizer>> made = make_localizer(Map(map), building_config(1));
  ASSERT_TRUE(made.ok()) << made.error();
  ASSERT_TRUE((*made)->set_pose_hint(Pose2(3.2, 2.1, 0.25), hint_covariance(0.5, 0.26)).ok());
  int verified = 0;
  for (const Step& s : drive(**made, map, start, Pose2(0.1, 0.0, 0.02), 30)) {
    if (s.result.status != LocalizationStatus::kLocalized) continue;
    ++verified;
    EXPECT_THAT(s.result.pose, PoseNear(s.truth, 0.15, 0.05));
  }
  EXPECT_GT(verified, 0);
}

TEST(GlobalLocalizer, RejectsABadPoseHintNamingTheField) {
  Result<std::unique_ptr<Localizer>> made =
      make_localizer(Map(multi_room_building()), building_config(1));
  ASSERT_TRUE(made.ok()) << made.error();
  Status s = (*made)->set_pose_hint(Pose2(3.0, 3.0, 0.0), PoseCovariance::Zero());
  ASSERT_FALSE(s.ok());
  EXPECT_THAT(s.error(), ::testing::HasSubstr("pose_hint.covariance is not positive definite"));
  s = (*made)->set_pose_hint(Pose2(-40.0, 3.0, 0.0), hint_covariance(0.5, 0.2));
  ASSERT_FALSE(s.ok());
  EXPECT_THAT(s.error(), ::testing::HasSubstr("outside the map's free space"));
  PoseCovariance skew = hint_covariance(0.5, 0.2);
  skew(0, 1) = 0.1;
  s = (*made)->set_pose_hint(Pose2(3.0, 3.0, 0.0), skew);
  ASSERT_FALSE(s.ok());
  EXPECT_THAT(s.error(), ::testing::HasSubstr("not symmetric"));
}

TEST(Localizer, ThePaperPairLocalizerRefusesAPoseHintSayingWhy) {
  LocalizerConfig config = paper_preset();
  Result<std::unique_ptr<Localizer>> made = make_localizer(Map(symmetric_room()), config);
  ASSERT_TRUE(made.ok()) << made.error();
  const Status s = (*made)->set_pose_hint(Pose2(3.0, 2.0, 0.0), hint_covariance(0.5, 0.2));
  ASSERT_FALSE(s.ok());
  EXPECT_THAT(s.error(), ::testing::HasSubstr("global localizer"));
}

// The robot cannot teleport (GlobalLocalizer::teleports()): carried from the left
// room to the top right one (24 m) while the odometry goes on, it is lost at once,
// but a re-fix far outside where the odometry puts its last verified pose waits
// until the scans rule that region out (no place there keeps its beams clear of
// mapped walls) or the region has grown to it. It is never fixed wrong, and found
// again. The rule bites here: the place is ready for a fix on some scans first.
TEST(GlobalLocalizer, ACarriedRobotIsFixedAgainOnlyOnceItsOldRegionIsRuledOut) {
  const WallMap map = multi_room_building();
  const RayWorld world = RayWorld::from_walls(map);
  const LidarLayout layout = flaser180_lidar_layout();
  const LocalizerConfig config = building_config(5);
  Result<std::unique_ptr<Localizer>> made = make_localizer(Map(map), config);
  ASSERT_TRUE(made.ok()) << made.error();
  auto* global = static_cast<GlobalLocalizer*>(made->get());
  const Pose2 odometry(0.1, 0.0, 0.01);  // says the robot drives on
  Pose2 truth(3.0, 3.0, 0.2);
  global->start_tracking(truth);
  int blocked = 0;
  int right_after_carry = 0;
  for (int i = 1; i <= 200; ++i) {
    // Carried at scan 11, then turning slowly where it was put down.
    truth = i == 11 ? Pose2(24.0, 16.0, 0.5) : truth * Pose2(0.02, 0.0, 0.05);
    const LocalizationResult r =
        global->process(simulate_scan(world, truth, layout, 0.2 * i), odometry);
    if (global->fix_blockers().teleport) {
      ++blocked;
      EXPECT_NE(r.status, LocalizationStatus::kLocalized) << "scan " << i;
    }
    if (r.status != LocalizationStatus::kLocalized) continue;
    const bool right = std::hypot(r.pose.x - truth.x, r.pose.y - truth.y) < 0.15;
    if (i > 10 + config.alm.lost_after_unverified) {
      EXPECT_TRUE(right) << "scan " << i;
      right_after_carry += right;
    }
  }
  EXPECT_GT(blocked, 0) << "the fix never had to wait for the old region";
  EXPECT_GT(right_after_carry, 0) << "never found again in the other room";
}

}  // namespace
}  // namespace psoloc
