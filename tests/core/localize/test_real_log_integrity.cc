// The default configuration on the first 1300 scans of the raw fr079 log (Kümmerle
// benchmark), from no initial pose, against a map built from the GMapping-corrected
// log: every LOCALIZED pose must be within 0.5 m and 10 deg of the GMapping pose of
// its scan (reference_poses/fr079.gfs_reference.txt covers 4791 of its 4934 scans).
// Near scan 855 the robot turns among things the map does not hold: the track
// misfits for 25 scans, slides 0.4 m and 27 deg, and used to re-verify itself there
// (5 wrong LOCALIZED poses, scans 881-885). Near scan 1150 it turns on the spot
// among unmapped clutter for ~100 scans, where places 20-32 m away fit the scans
// better than the right pose and one of them used to be fixed (scans 1190-1213):
// their beams cross mapped walls (free_space_check.h). Skips without ../shared/data.

#include <gtest/gtest.h>

#include <cmath>

#include "core/eval/trajectory_eval.h"
#include "core/geometry/angle.h"
#include "core/io/carmen_log.h"
#include "core/localize/make_localizer.h"
#include "core/mapping/occupancy_mapping.h"
#include "tests/support/shared_data.h"

namespace psoloc {
namespace {

constexpr const char* kCorrected = "data/stachniss_gfs_corrected/freiburg-079-corrected.log.gz";
constexpr const char* kRaw = "data/kuemmerle_slam_benchmark/fr079.clf.xz";
constexpr const char* kReference = "data/reference_poses/fr079.gfs_reference.txt";

TEST(RealLogIntegrity, Fr079FromScanZeroVerifiesNoWrongPose) {
  PSOLOC_REQUIRE_SHARED_FILE(kCorrected);
  PSOLOC_REQUIRE_SHARED_FILE(kRaw);
  PSOLOC_REQUIRE_SHARED_FILE(kReference);
  Result<CarmenLog> corrected = read_carmen_log(::psoloc::testing::shared_file(kCorrected));
  ASSERT_TRUE(corrected.ok()) << corrected.error();
  std::vector<PosedScan> posed;
  for (const LogScan& s : corrected->scans) posed.push_back({s.odometry, s.scan});
  Result<OccupancyGrid> map = build_occupancy_grid(posed, OccupancyMappingConfig{});
  ASSERT_TRUE(map.ok()) << map.error();

  CarmenReadOptions read;
  read.max_scans = 1300;
  Result<CarmenLog> log = read_carmen_log(::psoloc::testing::shared_file(kRaw), read);
  ASSERT_TRUE(log.ok()) << log.error();
  ASSERT_EQ(log->scans.size(), 1300U);
  Result<Trajectory> reference = read_reference_poses(::psoloc::testing::shared_file(kReference));
  ASSERT_TRUE(reference.ok()) << reference.error();

  LocalizerConfig config = default_preset();  // what `psoloc localize` runs without flags
  config.seed = 1;
  auto localizer = make_localizer(Map(std::move(map).value()), config);
  ASSERT_TRUE(localizer.ok()) << localizer.error();

  const std::vector<Pose2> deltas = odometry_deltas(*log);
  size_t verified = 0;
  size_t judged = 0;
  size_t wrong = 0;
  for (size_t i = 0; i < log->scans.size(); ++i) {
    const LocalizationResult r = (*localizer)->process(log->scans[i].scan, deltas[i]);
    if (r.status != LocalizationStatus::kLocalized) continue;
    ++verified;
    const std::optional<Pose2> truth = find_pose(*reference, log->scans[i].timestamp_s, 1e-5);
    if (!truth) continue;
    ++judged;
    const double error_m = std::hypot(r.pose.x - truth->x, r.pose.y - truth->y);
    const double error_deg = rad_to_deg(std::abs(angle_diff(r.pose.theta, truth->theta)));
    if (error_m > 0.5 || error_deg > 10.0) {
      ++wrong;
      ADD_FAILURE() << "scan " << i << ": LOCALIZED " << error_m << " m, " << error_deg
                    << " deg off the reference";
    }
  }
  EXPECT_EQ(wrong, 0U);
  // The robot is localized for most of the slice (the fix comes after ~20 scans;
  // the clutter near scan 1150 is rightly not LOCALIZED).
  EXPECT_GE(verified, 1000U);
  EXPECT_GE(judged, 0.9 * static_cast<double>(verified));
}

}  // namespace
}  // namespace psoloc
