// Continuous PSO-ALM tracking on the first 2500 scans of the raw Intel log
// (Kümmerle benchmark), against a map built from the GMapping-corrected log, from a
// known start pose. Checked with Kümmerle's relations. Skips without ../shared/data.

#include <gtest/gtest.h>

#include <algorithm>

#include "core/eval/trajectory_eval.h"
#include "core/io/carmen_log.h"
#include "core/io/log_posed_scans.h"
#include "core/localize/make_localizer.h"
#include "core/mapping/occupancy_mapping.h"
#include "tests/support/shared_data.h"

namespace psoloc {
namespace {

constexpr const char* kCorrected = "data/stachniss_gfs_corrected/intel-corrected.log.gz";
constexpr const char* kRaw = "data/kuemmerle_slam_benchmark/intel.clf.xz";
constexpr const char* kRelations = "data/kuemmerle_slam_benchmark/intel.relations";

TEST(RealLogTracking, IntelSliceIsTrackedAtGmappingAccuracy) {
  PSOLOC_REQUIRE_SHARED_FILE(kCorrected);
  PSOLOC_REQUIRE_SHARED_FILE(kRaw);
  PSOLOC_REQUIRE_SHARED_FILE(kRelations);
  Result<CarmenLog> corrected = read_carmen_log(::psoloc::testing::shared_file(kCorrected));
  ASSERT_TRUE(corrected.ok()) << corrected.error();
  const std::vector<PosedScan> posed = posed_scans(*corrected);
  Result<OccupancyGrid> map = build_occupancy_grid(posed, OccupancyMappingConfig{});
  ASSERT_TRUE(map.ok()) << map.error();

  CarmenReadOptions read;
  read.max_scans = 2500;
  Result<CarmenLog> log = read_carmen_log(::psoloc::testing::shared_file(kRaw), read);
  ASSERT_TRUE(log.ok()) << log.error();
  ASSERT_EQ(log->scans.size(), 2500U);

  LocalizerConfig config = default_preset();
  config.global.enabled = false;  // the start pose is known: tracking only
  config.tracking.start_from_initial_pose = true;
  // Scan 0 in the map frame: the reference pose of scan 169 moved back by the
  // odometry (reference_poses/intel.gfs_reference.txt).
  config.initial_pose = Pose2(-0.0952, -0.0929, deg_to_rad(6.088));
  auto localizer = make_localizer(Map(std::move(map).value()), config);
  ASSERT_TRUE(localizer.ok()) << localizer.error();

  const std::vector<Pose2> deltas = odometry_deltas(*log);
  Trajectory estimate;
  size_t localized = 0;
  for (size_t i = 0; i < log->scans.size(); ++i) {
    const LocalizationResult r = (*localizer)->process(log->scans[i].scan, deltas[i]);
    ASSERT_TRUE(r.has_pose) << "scan " << i << ": " << to_string(r.status);
    ASSERT_NE(r.status, LocalizationStatus::kLost) << "scan " << i;
    if (r.status == LocalizationStatus::kLocalized) ++localized;
    estimate.push_back({log->scans[i].timestamp_s, r.pose});
  }
  EXPECT_GE(static_cast<double>(localized), 0.98 * static_cast<double>(log->scans.size()));
  // The log's timestamps are not monotonic everywhere; find_pose needs them sorted.
  std::sort(estimate.begin(), estimate.end(), [](const StampedPose& a, const StampedPose& b) {
    return a.timestamp_s < b.timestamp_s;
  });

  Result<std::vector<Relation>> relations =
      read_relations(::psoloc::testing::shared_file(kRelations));
  ASSERT_TRUE(relations.ok()) << relations.error();
  const RelationErrors e = relation_errors(estimate, *relations);
  ASSERT_GT(e.within_span, 300U);
  EXPECT_EQ(e.evaluated, e.within_span);
  // GMapping's own poses: 3.6 cm, 0.42 deg. A slid or wrong track shows in max.
  EXPECT_LE(e.translation_m.mean, 0.035);
  EXPECT_LE(rad_to_deg(e.rotation_rad.mean), 0.5);
  EXPECT_LE(e.translation_m.max, 0.2);
  EXPECT_LE(rad_to_deg(e.rotation_rad.max), 5.0);
}

}  // namespace
}  // namespace psoloc
