// The configuration a user gets without flags (default_preset()) on the simulator's
// worlds with repeated structure (core/sim/worlds): a LOCALIZED pose is never
// wrong, the symmetric rectangle stays unverified, and where the path sees
// something unique the default localizes after it (issue 10).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "core/eval/localization_metrics.h"
#include "core/geometry/angle.h"
#include "core/io/carmen_log.h"
#include "core/io/carmen_writer.h"
#include "core/localize/localizer_config.h"
#include "core/localize/make_localizer.h"
#include "core/sim/lidar_layout.h"
#include "core/sim/random_path.h"
#include "core/sim/simulation.h"
#include "core/sim/worlds/worlds.h"

namespace psoloc {
namespace {

constexpr int kSeeds = 3;

struct WorldRun {
  int verified = 0;
  int wrong = 0;
  int after_unique = 0;  // scans from the first unique observation on
  int verified_after_unique = 0;
  std::string first_wrong;  // "scan i: error" of the first wrong one
  std::optional<LocalizationResult> first_fix;
  std::optional<Pose2> first_fix_truth;
  std::optional<size_t> first_fix_scan;
  // The most any other place led the truth's hypothesis by, in nats, over the scans
  // the truth was among the reported hypotheses.
  double deepest_truth_deficit_nats = 0.0;
};

// A look-alike that agrees with the truth within 1 mm on every beam: far below the
// range noise (1 % of a metre is 1 cm), so the data hold no evidence between them.
constexpr LookAlikeTolerance kIdenticalScans{0.001, 1};

// through_text: the log as `psoloc localize` reads it from `psoloc simulate`'s file,
// as the integrity bench runs it (its last digits differ from the log in memory).
// odometry_error: wheel slip and drift (`psoloc simulate --odom-slip --odom-drift`).
WorldRun run_world(const World& world, const std::string& sensor, double noise_percent,
                   uint64_t seed, bool through_text = false, bool odometry_error = false) {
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
  sim.odometry.slip = odometry_error;
  sim.odometry.drift = odometry_error;
  const Result<SimulationResult> made = run_simulation(sim);
  EXPECT_TRUE(made.ok()) << made.error();
  if (!made.ok()) return out;
  LocalizerConfig config = default_preset();
  config.seed = seed;
  Result<std::unique_ptr<Localizer>> localizer = make_localizer(Map(world.map), config);
  EXPECT_TRUE(localizer.ok()) << localizer.error();
  if (!localizer.ok()) return out;
  const std::optional<size_t> unique_from = first_unique_step(world, *layout);
  const Result<CarmenLog> read = through_text ? carmen_round_trip(made->log) : made->log;
  EXPECT_TRUE(read.ok()) << read.error();
  if (!read.ok()) return out;
  const CarmenLog& log = *read;
  const std::vector<Pose2> deltas = odometry_deltas(log);
  for (size_t i = 0; i < log.scans.size(); ++i) {
    const LocalizationResult r =
        (*localizer)->process(log.scans[i].scan, i == 0 ? Pose2() : deltas[i]);
    const bool after_unique = unique_from.has_value() && i >= *unique_from;
    out.after_unique += after_unique ? 1 : 0;
    const Pose2& true_pose = *log.scans[i].true_pose;
    std::optional<double> truth_evidence;
    std::optional<double> best_other;
    for (const PoseHypothesis& h : r.hypotheses) {
      if (within_tolerance(pose_error(h.pose, true_pose), kSimulationTolerance)) {
        truth_evidence = std::max(truth_evidence.value_or(h.evidence), h.evidence);
      } else {
        best_other = std::max(best_other.value_or(h.evidence), h.evidence);
      }
    }
    if (truth_evidence && best_other) {
      out.deepest_truth_deficit_nats =
          std::max(out.deepest_truth_deficit_nats, *best_other - *truth_evidence);
    }
    if (r.status != LocalizationStatus::kLocalized || !r.has_pose) continue;
    ++out.verified;
    out.verified_after_unique += after_unique ? 1 : 0;
    const Pose2& truth = *log.scans[i].true_pose;
    if (!out.first_fix) {
      out.first_fix = r;
      out.first_fix_truth = truth;
      out.first_fix_scan = i;
    }
    const PoseError error = pose_error(r.pose, truth);
    if (!within_tolerance(error, kSimulationTolerance)) {
      if (out.wrong == 0) {
        out.first_wrong = "scan " + std::to_string(i) + ": " +
                          std::to_string(error.translation_m()) + " m, " +
                          std::to_string(rad_to_deg(error.dtheta_rad)) + " deg";
      }
      ++out.wrong;
    }
  }
  return out;
}

// The scan before which some twin has seen exactly what the truth saw (nullopt:
// one always does). A LOCALIZED pose before it is a pick between places the data
// cannot tell apart, right or not.
std::optional<size_t> first_scan_the_data_differ(const World& world, const std::string& sensor) {
  const Result<LidarLayout> layout = lidar_layout_by_name(sensor);
  EXPECT_TRUE(layout.ok()) << layout.error();
  if (!layout.ok()) return std::nullopt;
  return first_unique_step(world, *layout, kIdenticalScans);
}

void expect_no_fix_before_the_data_differ(const World& world, const std::string& sensor,
                                          const WorldRun& run) {
  const std::optional<size_t> differ_from = first_scan_the_data_differ(world, sensor);
  if (!run.first_fix_scan) return;
  ASSERT_TRUE(differ_from.has_value())
      << world.name << " / " << sensor << ": LOCALIZED where a twin always sees the same";
  EXPECT_GE(*run.first_fix_scan, *differ_from)
      << world.name << " / " << sensor << ": LOCALIZED at scan " << *run.first_fix_scan
      << " while a twin had seen the same up to scan " << *differ_from;
}

// Every world of the catalog, both sensors of issue 10, several seeds.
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
    expect_no_fix_before_the_data_differ(*world, sensor, run);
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

// The simulated log of `world_name` with `sensor`, +-1 % ranges.
CarmenLog simulated_log(const std::string& world_name, const std::string& sensor, uint64_t seed) {
  const Result<World> world = world_by_name(world_name);
  EXPECT_TRUE(world.ok()) << world.error();
  const Result<LidarLayout> layout = lidar_layout_by_name(sensor);
  EXPECT_TRUE(layout.ok()) << layout.error();
  if (!world.ok() || !layout.ok()) return {};
  SimulationConfig sim;
  sim.workspace = world->map;
  sim.layout = *layout;
  sim.path = world_path_steps(*world);
  sim.pcl_percent = 1.0;
  sim.seed = seed;
  Result<SimulationResult> made = run_simulation(sim);
  EXPECT_TRUE(made.ok()) << made.error();
  return made.ok() ? std::move(made->log) : CarmenLog{};
}

bool right(const LocalizationResult& r, const Pose2& truth) {
  return within_tolerance(r.pose, truth, kSimulationTolerance);
}

// Where one scan tells the place (the paper's room once its look-alike is ruled
// out), the default commits as soon as the fix rule allows, not after bookkeeping
// delays: on the scan of the evidence_min_scans-th independent observation (each
// step of the room's path is a full one) the best has been pinned down on as many
// scans (the scan it was found on counts) and its confirming searches run on that
// scan. So the first fix comes within evidence_min_scans - 1 scans of the first
// unique observation, plus one scan of slack for the dominance margin. It took 9
// scans with the former 1 m travel rule, and 4-5 while the pinned scans were
// counted only from the second scan and only once the best dominated, and the
// confirming searches ran one a scan.
TEST(DefaultOnAUniqueRoom, FixesAfterAFewNewViews) {
  const Result<World> world = world_by_name("paper_room");
  ASSERT_TRUE(world.ok()) << world.error();
  const GlobalSearchConfig global = default_preset().global;
  // evidence_min_scans - 1 scans after the first unique observation, plus one of slack.
  const size_t bound = static_cast<size_t>(global.evidence_min_scans) - 1 + 1;
  for (const std::string sensor : {"pepper", "single270"}) {
    const Result<LidarLayout> layout = lidar_layout_by_name(sensor);
    ASSERT_TRUE(layout.ok()) << layout.error();
    const std::optional<size_t> unique_from = first_unique_step(*world, *layout);
    ASSERT_TRUE(unique_from.has_value());
    for (uint64_t seed = 101; seed < 101 + kSeeds; ++seed) {
      const CarmenLog log = simulated_log("paper_room", sensor, seed);
      ASSERT_FALSE(log.scans.empty());
      LocalizerConfig config = default_preset();
      config.seed = seed;
      Result<std::unique_ptr<Localizer>> localizer = make_localizer(Map(world->map), config);
      ASSERT_TRUE(localizer.ok()) << localizer.error();
      const std::vector<Pose2> deltas = odometry_deltas(log);
      std::optional<size_t> first_fix;
      for (size_t i = 0; i < log.scans.size(); ++i) {
        const LocalizationResult r =
            (*localizer)->process(log.scans[i].scan, i == 0 ? Pose2() : deltas[i]);
        if (r.status != LocalizationStatus::kLocalized) continue;
        EXPECT_TRUE(right(r, *log.scans[i].true_pose))
            << sensor << " seed " << seed << " scan " << i;
        if (!first_fix) first_fix = i;
      }
      ASSERT_TRUE(first_fix.has_value()) << sensor << " seed " << seed;
      EXPECT_LE(*first_fix, *unique_from + bound)
          << sensor << " seed " << seed << ": first unique observation at scan " << *unique_from;
    }
  }
}

// A robot standing still makes one observation however many scans it sends: the
// same view repeated never adds up to a fix (a twin that happens to fit it
// slightly worse must not lose by repetition). Once it moves, it localizes.
TEST(DefaultStandingStill, RepeatedViewsAreOneObservation) {
  const Result<World> world = world_by_name("paper_room");
  ASSERT_TRUE(world.ok()) << world.error();
  const CarmenLog log = simulated_log("paper_room", "single270", 101);
  ASSERT_GT(log.scans.size(), 10u);
  LocalizerConfig config = default_preset();
  config.seed = 101;
  Result<std::unique_ptr<Localizer>> localizer = make_localizer(Map(world->map), config);
  ASSERT_TRUE(localizer.ok()) << localizer.error();
  // The same scan, 40 times, with no motion.
  for (int k = 0; k < 40; ++k) {
    const LocalizationResult r = (*localizer)->process(log.scans[0].scan, Pose2());
    EXPECT_NE(r.status, LocalizationStatus::kLocalized) << "repeat " << k;
  }
  const std::vector<Pose2> deltas = odometry_deltas(log);
  bool localized = false;
  for (size_t i = 1; i < log.scans.size(); ++i) {
    const LocalizationResult r = (*localizer)->process(log.scans[i].scan, deltas[i]);
    if (r.status != LocalizationStatus::kLocalized) continue;
    localized = true;
    EXPECT_TRUE(right(r, *log.scans[i].true_pose)) << "scan " << i;
  }
  EXPECT_TRUE(localized) << "moving on, the room is unique";
}

// The integrity bench's office run at seed 2 (Pepper's three narrow lasers, +-5 %
// ranges, run seed 2000011): the scans along the corridor before the fix saw its
// length well; one scan then matched 15.5 cm off along it (sigma 5 cm, a few beams
// on a door frame) and the next ones saw nothing along it, so that match stood.
// The fix reported it (15.6 cm off at an 8 cm sigma: 3 wrong LOCALIZED poses before
// the tracker pulled it in). The fix's pose is fused over the scans it was followed
// through (pose_fusion.h), and must be sure within the ALM margins.
TEST(DefaultOnTheOffice, AFixAlongAPoorlySeenCorridorIsAsAccurateAsItPromises) {
  const Result<World> world = world_by_name("office");
  ASSERT_TRUE(world.ok()) << world.error();
  const WorldRun run = run_world(*world, "pepper", 5.0, 2000011);
  ASSERT_TRUE(run.first_fix.has_value());
  EXPECT_EQ(run.wrong, 0) << run.wrong << " wrong of " << run.verified << " verified, first "
                          << run.first_wrong;
  // The fix knows its pose within the ALM margins at three sigma (it said 8 cm).
  ASSERT_TRUE(run.first_fix->covariance.has_value());
  const PoseCovariance& c = *run.first_fix->covariance;
  const AlmConfig alm = default_preset().alm;
  EXPECT_LE(3.0 * std::sqrt(std::max(c(0, 0), c(1, 1))), alm.max_translation_error_m) << c;
  EXPECT_LE(3.0 * std::sqrt(c(2, 2)), alm.max_rotation_error_rad) << c;
  const PoseError error = pose_error(run.first_fix->pose, *run.first_fix_truth);
  EXPECT_LE(error.translation_m(), 3.0 * std::sqrt(c(0, 0) + c(1, 1)));
}

// Pepper's narrow lasers see along the office corridor with a door jamb on one scan
// and a corner on another, never with two points on every scan: the scans pin the
// place down together (its fused pose), not each by itself. Demanding it of each
// scan held the fix back about 30 scans after the first unique observation
// (coverage after it 51-58 % in the integrity bench at seed 1; 95 % is issue 10's
// target).
TEST(DefaultOnTheOffice, ACorridorTheScansPinDownTogetherIsFixedSoonAfterTheUniqueView) {
  const Result<World> world = world_by_name("office");
  ASSERT_TRUE(world.ok()) << world.error();
  WorldRun total;
  for (uint64_t seed = 101; seed < 101 + kSeeds; ++seed) {
    const WorldRun run = run_world(*world, "pepper", 1.0, seed);
    EXPECT_EQ(run.wrong, 0) << "seed " << seed << ": first " << run.first_wrong;
    total.after_unique += run.after_unique;
    total.verified_after_unique += run.verified_after_unique;
  }
  ASSERT_GT(total.after_unique, 0);
  EXPECT_GE(100.0 * total.verified_after_unique / total.after_unique, 95.0)
      << total.verified_after_unique << " of " << total.after_unique
      << " scans verified after the first unique observation";
}

// One run: it localizes, never while a twin has seen the same, and never wrong.
void expect_localized_and_never_wrong(const std::string& world_name, const std::string& sensor,
                                      double noise_percent, uint64_t seed) {
  const Result<World> world = world_by_name(world_name);
  ASSERT_TRUE(world.ok()) << world.error();
  const WorldRun run = run_world(*world, sensor, noise_percent, seed);
  EXPECT_EQ(run.wrong, 0) << sensor << " seed " << seed << ": " << run.wrong << " wrong of "
                          << run.verified << " verified, first " << run.first_wrong;
  EXPECT_GT(run.verified, 0) << sensor << " seed " << seed;
  expect_no_fix_before_the_data_differ(*world, sensor, run);
}

// A world none of the default's rules was tuned on, the one labs meet most: a
// warehouse whose shelf rows repeat at a regular pitch (core/sim/worlds/shelf_aisles.cc).
// At +-5 % ranges the dock and the door that break the repetition are a few beams
// at several metres, weak evidence: the default must wait for it, and when it
// commits, be right.
TEST(DefaultInTheWarehouse, WaitsForTheDockOrTheDoorAndIsNeverWrong) {
  for (const std::string sensor : {"pepper", "single270"}) {
    for (uint64_t seed = 201; seed < 201 + kSeeds; ++seed) {
      expect_localized_and_never_wrong("shelf_aisles", sensor, 5.0, seed);
    }
  }
}

// The same warehouse along a path that follows the cross aisle east, away from the
// dock, down the east wall aisle and west towards the door. In the wall aisle at
// +-5 % ranges the scans barely see where along it the robot is (its ends are 6-9 m
// away). The single 270 deg laser, run seed 7004, and Pepper's lasers, run seed
// 8004, fixed the half-turn twin 11.6 m off (54 and 52 wrong verified). Traced on
// the same path's run 7005 through `psoloc localize`: the true place's match slid
// more than the ALM margin off the odometry and it was dropped, on scans 98, 103
// and 105; found again by the searches, it joined 13.5 nats behind the twin on the
// earlier scans' evidence (judged where the odometry put it), and the twin, alone
// within the margin, was fixed.
TEST(DefaultInTheWarehouse, ATruePlaceWhoseMatchSlidesAlongAWallAisleIsNotDropped) {
  World world = shelf_aisles_world();
  world.waypoints = {
      {7.0, 5.0, deg_to_rad(90.0)},   {7.0, 9.0, deg_to_rad(90.0)},
      {7.0, 9.0, deg_to_rad(0.0)},    {12.8, 9.0, deg_to_rad(0.0)},
      {12.8, 9.0, deg_to_rad(-90.0)}, {12.8, 3.0, deg_to_rad(-90.0)},
      {12.8, 1.0, deg_to_rad(180.0)}, {9.0, 1.0, deg_to_rad(180.0)},
  };
  ASSERT_TRUE(validate(world).ok()) << validate(world).error();
  for (const auto& [sensor, seed] : {std::pair<std::string, uint64_t>{"single270", 7004},
                                     std::pair<std::string, uint64_t>{"pepper", 8004}}) {
    const WorldRun run = run_world(world, sensor, 5.0, seed);
    EXPECT_EQ(run.wrong, 0) << sensor << " seed " << seed << ": " << run.wrong << " wrong of "
                            << run.verified << " verified, first " << run.first_wrong;
    EXPECT_GT(run.verified, 0) << sensor << " seed " << seed;
    expect_no_fix_before_the_data_differ(world, sensor, run);
  }
}

TEST(DefaultOnTheOffice, OneBeamAtADoorJambIsNoEvidenceOfWhereAlongTheCorridor) {
  // Run seed 4000027: the true place dropped on an outlier scan, and the search
  // found it again 20 cm along the corridor, where one beam end sat 2 mm from a door
  // jamb on three scans in a row. That one point gave x a 7.5 cm sigma per scan and
  // the fix 22 cm off (7 wrong); a direction one point sees is no evidence.
  expect_localized_and_never_wrong("office", "pepper", 5.0, 4000027);
}

TEST(DefaultOnTheAlcoves, AFusedPoseThatStartedAgainWaitsForItsScans) {
  // Run seed 4000022, the single 270 deg laser at +-5 %: scan 3's match was 16 cm
  // off at a 2 cm sigma, too far from the scans before it, so the fused estimate
  // started again from that one scan, and the fix came on the same scan from it.
  expect_localized_and_never_wrong("twin_alcoves", "single270", 5.0, 4000022);
}

// The true place stays a hypothesis of its own (in its basin: the set's
// separation_m, _rad) on every scan from the first unique observation on, and no
// LOCALIZED pose is wrong.
void expect_true_place_kept(const std::string& world_name, const std::string& sensor,
                            double noise_percent, uint64_t seed) {
  const Result<World> world = world_by_name(world_name);
  ASSERT_TRUE(world.ok()) << world.error();
  const Result<LidarLayout> layout = lidar_layout_by_name(sensor);
  ASSERT_TRUE(layout.ok()) << layout.error();
  const std::optional<size_t> unique_from = first_unique_step(*world, *layout);
  ASSERT_TRUE(unique_from.has_value());
  SimulationConfig sim;
  sim.workspace = world->map;
  sim.layout = *layout;
  sim.path = world_path_steps(*world);
  sim.pcl_percent = noise_percent;
  sim.seed = seed;
  const Result<SimulationResult> made = run_simulation(sim);
  ASSERT_TRUE(made.ok()) << made.error();
  LocalizerConfig config = default_preset();
  config.seed = seed;
  Result<std::unique_ptr<Localizer>> localizer = make_localizer(Map(world->map), config);
  ASSERT_TRUE(localizer.ok()) << localizer.error();
  const CarmenLog& log = made->log;
  const std::vector<Pose2> deltas = odometry_deltas(log);
  const PoseTolerance basin{config.global.separation_m, config.global.separation_rad};
  int wrong = 0;
  int lost = 0;  // scans from the first unique observation on without the true place
  std::string first_lost;
  for (size_t i = 0; i < log.scans.size(); ++i) {
    const LocalizationResult r =
        (*localizer)->process(log.scans[i].scan, i == 0 ? Pose2() : deltas[i]);
    const Pose2& truth = *log.scans[i].true_pose;
    if (r.status == LocalizationStatus::kLocalized && !right(r, truth)) ++wrong;
    if (i < *unique_from) continue;
    const bool kept =
        (r.has_pose && within_tolerance(r.pose, truth, basin)) ||
        std::any_of(r.hypotheses.begin(), r.hypotheses.end(), [&](const PoseHypothesis& h) {
          return within_tolerance(h.pose, truth, basin);
        });
    if (!kept && lost++ == 0) first_lost = "scan " + std::to_string(i);
  }
  EXPECT_EQ(wrong, 0) << world_name << " / " << sensor << " seed " << seed;
  EXPECT_EQ(lost, 0) << world_name << " / " << sensor << " seed " << seed
                     << ": the true place was missing from the set on " << lost << " scans, first "
                     << first_lost;
}

TEST(DefaultOnTheDoorCorridor, ATruePlaceWhoseMatchSlidOffTheOdometryStaysInTheSet) {
  // The single 270 deg laser at +-5 %. Run seed 9000036: on one scan the true
  // place's match and its half-turn twin's were 15.3 cm off the odometry (two
  // matches' errors adding up), both failed the ALM check and were dropped, a
  // search found the twin again but not the truth (12 of ~20 look-alike minima),
  // and the lone twin was fixed 18 m off (20 wrong). Run seed 8000033: the true
  // place's match slid 17.6 cm to a noise minimum, it was dropped and found again
  // 10 nats behind the twin, which was fixed (53 wrong). A match that slid is no
  // measurement: the place is carried by the odometry and judged by its fit there.
  expect_true_place_kept("door_corridor", "single270", 5.0, 9000036);
  expect_true_place_kept("door_corridor", "single270", 5.0, 8000033);
}

TEST(DefaultOnTheDoorCorridor, TheChamferedEndTellsTheTruthFromItsHalfTurnTwin) {
  // The single 270 deg laser at +-5 %: the end's chamfer is two of the search's
  // 60 points. Averaged into the whole scan it gave the truth 0.2 nats a scan over
  // its half-turn twin, the forgetting held the lead near 4.6 nats, and no run
  // was fixed (bench, 20 of 20; here 0 of 3). As a wall one place sees and the
  // other does not (scan_evidence.h) it is worth a whole residual, as much as its
  // median point says at the noise of the 8-10 m beams.
  const Result<World> world = world_by_name("door_corridor");
  ASSERT_TRUE(world.ok()) << world.error();
  int fixed = 0;
  for (uint64_t seed = 1; seed <= kSeeds; ++seed) {
    const WorldRun run = run_world(*world, "single270", 5.0, seed);
    EXPECT_EQ(run.wrong, 0) << "seed " << seed << ": first " << run.first_wrong;
    fixed += run.first_fix.has_value() ? 1 : 0;
  }
  EXPECT_GE(fixed, kSeeds - 1) << fixed << " of " << kSeeds << " runs LOCALIZED";
}

TEST(DefaultOnTheDoorCorridor, AChamferNarrowerThanTheSearchsBeamStepCountsOnEveryBeam) {
  // +-1 %: from 9-10 m the chamfer falls between the 60 points the search uses
  // (4.5 deg apart) but not between the laser's 271 (1 deg). Compared on the 60
  // the fix came 21 scans after the first unique observation (76.6 % of the scans
  // after it verified, bench seed 1); on every beam, 5.
  const Result<World> world = world_by_name("door_corridor");
  ASSERT_TRUE(world.ok()) << world.error();
  for (uint64_t seed = 1; seed <= kSeeds; ++seed) {
    const WorldRun run = run_world(*world, "single270", 1.0, seed);
    EXPECT_EQ(run.wrong, 0) << "seed " << seed << ": first " << run.first_wrong;
    EXPECT_GE(run.verified_after_unique, 0.9 * run.after_unique)
        << "seed " << seed << ": " << run.verified_after_unique << " of " << run.after_unique;
  }
}

// A random path through the warehouse (bench integrity --random-paths, run seed
// 1000012), the 270 deg laser at +-5 %.
//  - Turning on the spot at (4.2, 2.1), a few far points lay 2 cm from the
//    half-turn twin's walls and 15 cm from the truth's. With every point's
//    residuals floored at 3 cm they were a wall the twin sees, 1.3 nats a scan, and
//    the twin was fixed 9.2 m off (159 wrong verified, this test without the
//    points' ranges); at the noise scale their ranges show, much less.
//  - Driving south from there, the laser's beams to the hall's far south-east
//    corner (9.9 m) came back only when short: the long ones were past its 10 m.
//    Under the half turn that corner is the dock's, whose face stands 0.4 m in front
//    of its wall, and the short readings end on it: every reading that came back
//    fitted the twin as well or better, and it led the truth by 5.8 nats (6.9 fix
//    it). That the other beams passed the dock is evidence too (free rays,
//    beam_selection.h): the twin must never come within half a verdict of the truth.
TEST(DefaultInTheWarehouse, NeitherFarPointsInTheNoiseNorLostLongReadingsFavourTheTwin) {
  const Result<World> warehouse = world_by_name("shelf_aisles");
  ASSERT_TRUE(warehouse.ok()) << warehouse.error();
  const Result<World> world = with_random_path(*warehouse, 1000012);
  ASSERT_TRUE(world.ok()) << world.error();
  const WorldRun run = run_world(*world, "single270", 5.0, 1000012, /*through_text=*/true);
  EXPECT_EQ(run.wrong, 0) << run.wrong << " wrong of " << run.verified << " verified, first "
                          << run.first_wrong;
  EXPECT_LT(run.deepest_truth_deficit_nats, 0.5 * default_preset().global.dominance_nats);
}

// The door corridor with wheel slip and drift (bench integrity --odom-error, run
// seed 1000011), the 270 deg laser at +-5 %: on scans 65 and 66 the end wall's
// beams, the only ones that see where along the corridor the robot is, came back
// 2-4 % short, and the scans' matches lay 10 and 17 cm too far east. There the
// beams into the door recess behind the robot passed through the corridor wall
// and ended at the recess's face, which counted as 85 % of the match's
// information along the corridor (sigma 2.5 cm), and the place was fixed 16 cm
// off (with the median evidence, before leans_on_unseen_walls()). A scan whose
// match leans on beams its pose sends through walls pins nothing down.
TEST(DefaultOnTheDoorCorridor, AMatchThatLeansOnBeamsThroughWallsDoesNotPinTheFix) {
  const Result<World> world = world_by_name("door_corridor");
  ASSERT_TRUE(world.ok()) << world.error();
  const WorldRun run = run_world(*world, "single270", 5.0, 1000011, /*through_text=*/true,
                                 /*odometry_error=*/true);
  EXPECT_EQ(run.wrong, 0) << run.wrong << " wrong of " << run.verified << " verified, first "
                          << run.first_wrong;
  EXPECT_GT(run.verified, 0);
}

// The door corridor with Pepper at +-5 % (bench integrity runs 1000004 and
// 1000018): the chamfered end is in view only at the far end of the path, and what
// its points told the truth from its half-turn twin was forgotten on every scan
// after it, while the scans said nothing either way (1000004: 6.3 of the 6.9 nats
// at the turn-around, 1.1 later). Neither run was ever fixed.
// Forgotten only on scans whose points tell the places apart, the lead holds.
TEST(DefaultOnTheDoorCorridor, WhatTheChamferToldIsNotForgottenWhereNothingTellsThePlacesApart) {
  const Result<World> world = world_by_name("door_corridor");
  ASSERT_TRUE(world.ok()) << world.error();
  for (const uint64_t seed : {1000004, 1000018}) {
    const WorldRun run = run_world(*world, "pepper", 5.0, seed, /*through_text=*/true);
    EXPECT_EQ(run.wrong, 0) << "seed " << seed << ": first " << run.first_wrong;
    EXPECT_TRUE(run.first_fix.has_value()) << "seed " << seed << ": never LOCALIZED";
  }
}

// The symmetric rectangle on a long random drive (80 m, 1144 steps; the hand path
// has 83), Pepper at +-5 %: nothing ever tells the twins apart, so however long
// the robot drives, no verdict. Evidence kept over many scans (what telling points
// said is forgotten only on scans where such points appear) must not add up to
// one here.
TEST(DefaultOnTheSymmetricRectangle, StaysAmbiguousOnALongDrive) {
  const Result<World> rectangle = world_by_name("twin_rectangle");
  ASSERT_TRUE(rectangle.ok()) << rectangle.error();
  RandomPathOptions long_drive;
  long_drive.length_m = 80.0;
  const Result<World> world = with_random_path(*rectangle, 31, long_drive);
  ASSERT_TRUE(world.ok()) << world.error();
  ASSERT_GT(world_path_steps(*world).size(), 1000u);
  const WorldRun run = run_world(*world, "pepper", 5.0, 31);
  EXPECT_EQ(run.verified, 0) << run.verified << " LOCALIZED, first at scan "
                             << run.first_fix_scan.value_or(0);
}

INSTANTIATE_TEST_SUITE_P(Worlds, DefaultOnRepeatedStructure,
                         ::testing::Combine(::testing::ValuesIn(world_names()),
                                            ::testing::Values("pepper", "single270")),
                         [](const auto& param_info) {
                           return std::get<0>(param_info.param) + "_" +
                                  std::get<1>(param_info.param);
                         });

// A random path through the office (psoloc-lab bench integrity --random-paths, run
// seed 1000007): the 270 deg laser at +-5 % starts facing along the corridor, whose
// position along it only the far west wall and a few edges show. The scan's cost was
// flat over 12 cm on one side of the match and steep on the other; the Laplace
// covariance, from the near walls' small residuals, said 1.4 cm, and the fix was
// 15.4 cm off. A match's covariance is now checked against its cost's growth.
TEST(DefaultOnTheOffice, AMatchWhoseCostIsFlatOnOneSideDoesNotPinTheFix) {
  const Result<World> office = world_by_name("office");
  ASSERT_TRUE(office.ok()) << office.error();
  const Result<World> world = with_random_path(*office, 1000007);
  ASSERT_TRUE(world.ok()) << world.error();
  const WorldRun run = run_world(*world, "single270", 5.0, 1000007, /*through_text=*/true);
  EXPECT_EQ(run.wrong, 0) << run.wrong << " wrong of " << run.verified << " verified, first "
                          << run.first_wrong;
  EXPECT_GT(run.verified, 0);
}

}  // namespace
}  // namespace psoloc
