// The default configuration on the first 1300 scans of the raw fr079 log (Kümmerle
// benchmark), from no initial pose, against a map built from the GMapping-corrected
// log: every LOCALIZED pose must be within 0.5 m and 10 deg of the GMapping pose of
// its scan (reference_poses/fr079.gfs_reference.txt covers 4791 of its 4934 scans).
// Near scan 855 the robot turns among things the map does not hold: the track
// misfits for 25 scans, slides 0.4 m and 27 deg, and used to re-verify itself there
// (5 wrong LOCALIZED poses, scans 881-885). Near scan 1150 it turns on the spot
// among unmapped clutter for ~100 scans, where places 20-32 m away fit the scans
// better than the right pose and one of them used to be fixed (scans 1190-1213):
// their beams cross mapped walls (free_space_check.h). mit-csail, the whole log:
// near scan 325 the odometry stalls for 4 scans and then reports 0.85 m and 50 deg
// in one; the track used to follow the scans through the stall and then take the
// jump too (LOCALIZED 0.4 m, 25 deg off), each step within the ALM margins (ALM
// over a window, alm_window.h). Skips without ../shared/data.

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <vector>

#include "core/eval/localization_metrics.h"
#include "core/eval/reference_check.h"
#include "core/eval/trajectory_eval.h"
#include "core/fitness/fitness.h"
#include "core/geometry/angle.h"
#include "core/io/carmen_log.h"
#include "core/io/log_posed_scans.h"
#include "core/localize/make_localizer.h"
#include "core/localize/prepared_map.h"
#include "core/mapping/occupancy_mapping.h"
#include "core/scan/beam_selection.h"
#include "tests/support/shared_data.h"

namespace psoloc {
namespace {

constexpr const char* kCorrected = "data/stachniss_gfs_corrected/freiburg-079-corrected.log.gz";
constexpr const char* kRaw = "data/kuemmerle_slam_benchmark/fr079.clf.xz";
constexpr const char* kReference = "data/reference_poses/fr079.gfs_reference.txt";
// Skips the test (a macro: GTEST_SKIP returns from the test body) without fr079's files.
#define PSOLOC_REQUIRE_FR079()              \
  do {                                      \
    PSOLOC_REQUIRE_SHARED_FILE(kCorrected); \
    PSOLOC_REQUIRE_SHARED_FILE(kRaw);       \
    PSOLOC_REQUIRE_SHARED_FILE(kReference); \
  } while (0)

struct Outcome {
  size_t verified = 0;
  size_t judged = 0;
  size_t wrong = 0;
};

// Scans [first, first + count) of the raw log through a fresh default localizer.
Outcome run_slice(size_t first, size_t count, uint64_t seed) {
  Outcome out;
  Result<CarmenLog> corrected = read_carmen_log(::psoloc::testing::shared_file(kCorrected));
  EXPECT_TRUE(corrected.ok()) << corrected.error();
  if (!corrected.ok()) return out;
  const std::vector<PosedScan> posed = posed_scans(*corrected);
  Result<OccupancyGrid> map = build_occupancy_grid(posed, OccupancyMappingConfig{});
  EXPECT_TRUE(map.ok()) << map.error();
  if (!map.ok()) return out;

  CarmenReadOptions read;
  read.max_scans = first + count;
  Result<CarmenLog> log = read_carmen_log(::psoloc::testing::shared_file(kRaw), read);
  EXPECT_TRUE(log.ok()) << log.error();
  if (!log.ok() || log->scans.size() != first + count) return out;
  Result<Trajectory> reference = read_reference_poses(::psoloc::testing::shared_file(kReference));
  EXPECT_TRUE(reference.ok()) << reference.error();
  if (!reference.ok()) return out;

  LocalizerConfig config = default_preset();  // what `psoloc localize` runs without flags
  config.seed = seed;
  auto localizer = make_localizer(Map(std::move(map).value()), config);
  EXPECT_TRUE(localizer.ok()) << localizer.error();
  if (!localizer.ok()) return out;

  const std::vector<Pose2> deltas = odometry_deltas(*log);
  for (size_t i = first; i < first + count; ++i) {
    const LocalizationResult r =
        (*localizer)->process(log->scans[i].scan, i == first ? Pose2() : deltas[i]);
    if (r.status != LocalizationStatus::kLocalized) continue;
    ++out.verified;
    const std::optional<Pose2> truth = find_pose(*reference, log->scans[i].timestamp_s, 1e-5);
    if (!truth) continue;
    ++out.judged;
    const PoseError error = pose_error(r.pose, *truth);
    if (!within_tolerance(error, kReferenceTolerance)) {
      ++out.wrong;
      ADD_FAILURE() << "scan " << i << ": LOCALIZED " << error.translation_m() << " m, "
                    << rad_to_deg(error.dtheta_rad) << " deg off the reference";
    }
  }
  return out;
}

TEST(RealLogIntegrity, Fr079FromScanZeroVerifiesNoWrongPose) {
  PSOLOC_REQUIRE_FR079();
  const Outcome o = run_slice(0, 1300, 1);
  EXPECT_EQ(o.wrong, 0U);
  // The robot is localized for most of the slice (the fix comes after ~20 scans;
  // the clutter near scan 1150 is rightly not LOCALIZED).
  EXPECT_GE(o.verified, 1000U);
  EXPECT_GE(o.judged, 0.9 * static_cast<double>(o.verified));
}

TEST(RealLogIntegrity, Fr079ALostTrackIsNoWrongFix) {
  // The bench's window at scan 874 (seed 3): near scan 1405 the track stops
  // following the robot (it moves 2.3 m, the track 0.3 m) and misfits; it used to
  // be lost without a rival at the true place, and a place 32 m away was fixed
  // (scans 1456-1489).
  PSOLOC_REQUIRE_FR079();
  const Outcome o = run_slice(874, 650, 3);
  EXPECT_EQ(o.wrong, 0U);
  EXPECT_GE(o.verified, 400U);
}

TEST(RealLogIntegrity, Fr079ARefixAfterALostTrackAgreesWithItsScans) {
  // The whole log, seed 1. At scan 4362 the track misfits in a fast turn and is
  // lost; acquisition starts over. The place the slid track had fitted leads before
  // the true one is found (scan 4369), which joins 12 nats behind (its history was
  // judged against the slid fits) and gains a fraction of an observation a scan
  // while the robot turns. With the fix counting its pinned run from the scan a
  // place is found on, that place was fixed at scan 4372, 0.8 m off at fit 0.13,
  // while the hypothesis at the true place fit 0.07 on that scan and the three
  // before it (2 wrong LOCALIZED poses). Those scans contradict it
  // (scan_agreement.h): the fix waits, and comes at the true place 6 scans later.
  PSOLOC_REQUIRE_FR079();
  const Outcome o = run_slice(0, 4934, 1);  // fr079.clf: 4934 scans
  EXPECT_EQ(o.wrong, 0U);
  EXPECT_GE(o.verified, 4000U);
}

TEST(RealLogIntegrity, Fr079AFixInTheClutterHoldsOnEveryScanOfItsRun) {
  // The bench's window at scan 437 with seed 3 (bench integrity --seed 2). Near
  // scan 1150 the robot turns among clutter the map does not hold, and a lone
  // place 23 m away leads. Its beams crossed mapped walls on 5 of the 6 scans
  // before its fix and it fit 1.08 on one; the fix checked the fit and the free
  // space on the fix scan only (the confirming searches run back to back on it),
  // and fixed it on the first scan that passed both (15 wrong LOCALIZED poses).
  // Every scan of the pinned run must pass them.
  PSOLOC_REQUIRE_FR079();
  const Outcome o = run_slice(437, 1000, 3);
  EXPECT_EQ(o.wrong, 0U);
  EXPECT_GE(o.verified, 600U);
}

TEST(RealLogIntegrity, Fr079ARefixInTheClutterStaysWhereTheRobotCanBe) {
  // The whole log's first 1300 scans, seed 2 (bench integrity --seed 2). Near scan
  // 1150 the robot turns on the spot among clutter the map does not hold and the
  // track is lost; no hypothesis is at the true place (it fits badly there) and the
  // best wrong one, a lone place 22 m away, was fixed at scan 1206 (15 wrong
  // LOCALIZED poses, scans 1206-1224), 3 m of odometry after the last verified
  // pose. A re-fix outside where the odometry puts that pose needs the scan to rule
  // the region out (GlobalLocalizer::teleports()).
  PSOLOC_REQUIRE_FR079();
  const Outcome o = run_slice(0, 1300, 2);
  EXPECT_EQ(o.wrong, 0U);
  EXPECT_GE(o.verified, 1000U);
}

constexpr const char* kCsailCorrected = "data/stachniss_gfs_corrected/csail-corrected.log.gz";
constexpr const char* kCsailRaw = "data/kuemmerle_slam_benchmark/mit-csail.clf.xz";
constexpr const char* kCsailReference = "data/reference_poses/mit-csail.gfs_reference.txt";

TEST(RealLogIntegrity, MitCsailAStalledOdometryIsNoWrongPose) {
  PSOLOC_REQUIRE_SHARED_FILE(kCsailCorrected);
  PSOLOC_REQUIRE_SHARED_FILE(kCsailRaw);
  PSOLOC_REQUIRE_SHARED_FILE(kCsailReference);
  Result<CarmenLog> corrected = read_carmen_log(::psoloc::testing::shared_file(kCsailCorrected));
  ASSERT_TRUE(corrected.ok()) << corrected.error();
  Result<OccupancyGrid> grid =
      build_occupancy_grid(posed_scans(*corrected), OccupancyMappingConfig{});
  ASSERT_TRUE(grid.ok()) << grid.error();
  Result<CarmenLog> log = read_carmen_log(::psoloc::testing::shared_file(kCsailRaw));
  ASSERT_TRUE(log.ok()) << log.error();
  Result<Trajectory> reference =
      read_reference_poses(::psoloc::testing::shared_file(kCsailReference));
  ASSERT_TRUE(reference.ok()) << reference.error();

  LocalizerConfig config = default_preset();  // `psoloc localize` without flags, seed 1
  config.seed = 1;
  auto prepared = prepare_map(Map(std::move(grid).value()), config.distance);
  ASSERT_TRUE(prepared.ok()) << prepared.error();
  auto localizer = make_localizer(*prepared, config);
  ASSERT_TRUE(localizer.ok()) << localizer.error();
  // The GMapping reference is itself off in some fast turns (scans 264, 1733 and
  // 1889-1893, 10-20 deg): a scan is judged only where it does not contradict its
  // reference (core/eval/reference_check.h, the benches' rule too).
  ScanFitness fitness(*(*prepared)->distance, nullptr, config.fitness);
  const std::vector<Pose2> deltas = odometry_deltas(*log);
  size_t verified = 0;
  size_t judged = 0;
  size_t contradicted = 0;
  size_t wrong = 0;
  for (size_t i = 0; i < log->scans.size(); ++i) {
    const LocalizationResult r = (*localizer)->process(log->scans[i].scan, deltas[i]);
    if (r.status != LocalizationStatus::kLocalized) continue;
    ++verified;
    const std::optional<Pose2> truth = find_pose(*reference, log->scans[i].timestamp_s, 1e-5);
    if (!truth) continue;
    fitness.set_points(select_wall_points(log->scans[i].scan, config.beams));
    if (fitness.point_count() < kMinWallPoints ||
        reference_contradicted(fitness, *truth, kReferenceTolerance.rotation_rad)) {
      ++contradicted;
      continue;
    }
    ++judged;
    const PoseError error = pose_error(r.pose, *truth);
    if (within_tolerance(error, kReferenceTolerance)) continue;
    ++wrong;
    ADD_FAILURE() << "scan " << i << ": LOCALIZED " << error.translation_m() << " m, "
                  << rad_to_deg(error.dtheta_rad) << " deg off the reference";
  }
  EXPECT_EQ(wrong, 0U);
  EXPECT_GE(verified, 1800U);  // of 1988 scans
  EXPECT_GE(judged, 350U) << contradicted << " references were contradicted by their scans";
}

}  // namespace
}  // namespace psoloc
