// A wall map built from a real GMapping-corrected log (`map build --walls`) localizes
// the raw log it came from, with the default configuration and no initial pose:
// no wrong verified pose, scored against reference_poses. Skips without ../shared/data.

#include <gtest/gtest.h>

#include <cmath>

#include "core/config/config_presets.h"
#include "core/eval/localization_metrics.h"
#include "core/eval/trajectory_eval.h"
#include "core/geometry/angle.h"
#include "core/io/carmen_log.h"
#include "core/io/log_posed_scans.h"
#include "core/localize/make_localizer.h"
#include "core/mapping/wall_map_from_scans.h"
#include "tests/support/shared_data.h"

namespace psoloc {
namespace {

constexpr const char* kCorrected = "data/stachniss_gfs_corrected/intel-corrected.log.gz";
constexpr const char* kRaw = "data/kuemmerle_slam_benchmark/intel.clf.xz";
constexpr const char* kReference = "data/reference_poses/intel.gfs_reference.txt";

TEST(WallMapRealLog, IntelWallMapLocalizesItsRawLogWithNoWrongVerifiedPose) {
  PSOLOC_REQUIRE_SHARED_FILE(kCorrected);
  PSOLOC_REQUIRE_SHARED_FILE(kRaw);
  PSOLOC_REQUIRE_SHARED_FILE(kReference);
  Result<CarmenLog> corrected = read_carmen_log(::psoloc::testing::shared_file(kCorrected));
  ASSERT_TRUE(corrected.ok()) << corrected.error();
  const std::vector<PosedScan> posed = posed_scans(*corrected);
  Result<WallMapBuild> build =
      build_wall_map_from_scans(posed, LineExtractionConfig{}, OccupancyMappingConfig{});
  ASSERT_TRUE(build.ok()) << build.error();
  EXPECT_TRUE(build->fitness.fit) << describe(build->fitness);

  // The first 5000 scans (a third of the log, every part of the building): ~5 s.
  CarmenReadOptions read;
  read.max_scans = 5000;
  Result<CarmenLog> raw = read_carmen_log(::psoloc::testing::shared_file(kRaw), read);
  ASSERT_TRUE(raw.ok()) << raw.error();
  Result<Trajectory> reference = read_reference_poses(::psoloc::testing::shared_file(kReference));
  ASSERT_TRUE(reference.ok()) << reference.error();
  Result<LocalizerConfig> config = preset_config("default");
  ASSERT_TRUE(config.ok()) << config.error();
  auto localizer = make_localizer(Map(build->map), *config);
  ASSERT_TRUE(localizer.ok()) << localizer.error();

  const std::vector<Pose2> deltas = odometry_deltas(*raw);
  size_t verified = 0, judged = 0, wrong = 0;
  double error_sum = 0.0;
  for (size_t i = 0; i < raw->scans.size(); ++i) {
    const LocalizationResult r = (*localizer)->process(raw->scans[i].scan, deltas[i]);
    if (r.status != LocalizationStatus::kLocalized || !r.has_pose) continue;
    ++verified;
    const std::optional<Pose2> truth = find_pose(*reference, raw->scans[i].timestamp_s, 1e-5);
    if (!truth) continue;
    ++judged;
    const PoseError error = pose_error(r.pose, *truth);
    error_sum += error.translation_m();
    const bool is_wrong = !within_tolerance(error, kReferenceTolerance);
    wrong += is_wrong;
    EXPECT_FALSE(is_wrong) << "scan " << i << ": " << error.translation_m() << " m, "
                           << rad_to_deg(error.dtheta_rad) << " deg off";
  }
  EXPECT_EQ(wrong, 0U);
  EXPECT_GE(static_cast<double>(verified), 0.9 * static_cast<double>(raw->scans.size()));
  ASSERT_GT(judged, 100U);
  // GMapping's own accuracy on Intel is a few cm (data README: 3.6 cm on relations).
  EXPECT_LT(error_sum / static_cast<double>(judged), 0.06);
}

}  // namespace
}  // namespace psoloc
