// PreparedMap: localizers built on one prepared map share its field and search
// space, build none of their own, and compute what a localizer with its own map does.
#include "core/localize/prepared_map.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <thread>
#include <vector>

#include "core/distance/distance_field.h"
#include "core/localize/make_localizer.h"
#include "core/sim/lidar_layout.h"
#include "core/sim/lidar_simulator.h"
#include "tests/support/building_maps.h"
#include "tests/support/largest_allocation.h"

namespace psoloc {
namespace {

using ::psoloc::testing::LargestAllocation;
using ::psoloc::testing::multi_room_building;

// The poses a localizer reports along a short straight drive in the building.
std::vector<LocalizationResult> drive(Localizer& localizer) {
  const RayWorld world = RayWorld::from_walls(multi_room_building());
  const LidarLayout layout = flaser180_lidar_layout();
  const Pose2 step(0.1, 0.0, 0.02);
  Pose2 pose(14.0, 5.0, 1.0);
  std::vector<LocalizationResult> out;
  for (int i = 0; i < 6; ++i) {
    if (i > 0) pose = pose * step;
    out.push_back(
        localizer.process(simulate_scan(world, pose, layout, 0.2 * i), i == 0 ? Pose2() : step));
  }
  return out;
}

void expect_same(const std::vector<LocalizationResult>& a,
                 const std::vector<LocalizationResult>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].status, b[i].status) << "scan " << i;
    EXPECT_EQ(a[i].pose.x, b[i].pose.x) << "scan " << i;
    EXPECT_EQ(a[i].pose.y, b[i].pose.y) << "scan " << i;
    EXPECT_EQ(a[i].pose.theta, b[i].pose.theta) << "scan " << i;
    EXPECT_EQ(a[i].evaluations, b[i].evaluations) << "scan " << i;
  }
}

size_t field_bytes(const PreparedMap& prepared) {
  const auto* field = dynamic_cast<const DistanceField*>(prepared.distance.get());
  return field == nullptr ? 0 : field->memory_bytes();
}

TEST(PreparedMap, BuildingPresetLocalizerAllocatesNoField) {
  const LocalizerConfig config = default_preset();
  Result<std::shared_ptr<const PreparedMap>> prepared =
      prepare_map(Map(multi_room_building()), config.distance);
  ASSERT_TRUE(prepared.ok()) << prepared.error();
  const size_t field = field_bytes(**prepared);
  ASSERT_GT(field, 0u) << "the default distance mode is a distance field";
  {
    // A localizer with its own map builds the field: the measure sees it.
    LargestAllocation largest;
    ASSERT_TRUE(make_localizer(Map(multi_room_building()), config).ok());
    EXPECT_GE(largest.bytes(), field);
  }
  LargestAllocation largest;
  Result<std::unique_ptr<Localizer>> shared = make_localizer(*prepared, config);
  ASSERT_TRUE(shared.ok()) << shared.error();
  // The global localizer and its tracker both read the prepared field.
  EXPECT_LT(largest.bytes(), field);
  EXPECT_GE(prepared->use_count(), 2);
}

TEST(PreparedMap, SharedLocalizersComputeWhatOwnMapLocalizersDo) {
  const LocalizerConfig config = default_preset();
  Result<std::unique_ptr<Localizer>> own = make_localizer(Map(multi_room_building()), config);
  ASSERT_TRUE(own.ok()) << own.error();
  const std::vector<LocalizationResult> expected = drive(**own);

  Result<std::shared_ptr<const PreparedMap>> prepared =
      prepare_map(Map(multi_room_building()), config.distance);
  ASSERT_TRUE(prepared.ok()) << prepared.error();
  Result<std::unique_ptr<Localizer>> a = make_localizer(*prepared, config);
  Result<std::unique_ptr<Localizer>> b = make_localizer(*prepared, config);
  ASSERT_TRUE(a.ok() && b.ok());
  // Two sessions at once on the same prepared map (TSan checks the reads).
  std::vector<LocalizationResult> from_a;
  std::vector<LocalizationResult> from_b;
  std::thread other([&] { from_b = drive(**b); });
  from_a = drive(**a);
  other.join();
  expect_same(expected, from_a);
  expect_same(expected, from_b);
}

TEST(PreparedMap, RefusesAConfigWithOtherDistanceSettings) {
  LocalizerConfig config = default_preset();
  Result<std::shared_ptr<const PreparedMap>> prepared =
      prepare_map(Map(multi_room_building()), config.distance);
  ASSERT_TRUE(prepared.ok()) << prepared.error();
  config.distance.field_resolution_m *= 2.0;
  Result<std::unique_ptr<Localizer>> made = make_localizer(*prepared, config);
  ASSERT_FALSE(made.ok());
  EXPECT_THAT(made.error(), ::testing::HasSubstr("distance"));
}

TEST(PreparedMap, ComparesOnlyTheParametersOfTheMode) {
  DistanceConfig a;
  DistanceConfig b;
  b.point_spacing_m = a.point_spacing_m * 3.0;  // unused by the distance field
  EXPECT_TRUE(same_distance_structure(a, b));
  b.field_margin_m = a.field_margin_m + 0.5;
  EXPECT_FALSE(same_distance_structure(a, b));
  b = a;
  b.mode = DistanceMode::kExactSegments;
  EXPECT_FALSE(same_distance_structure(a, b));
}

TEST(PreparedMap, NamesTheMapWhenItCannotBePrepared) {
  Result<std::shared_ptr<const PreparedMap>> prepared = prepare_map(Map(WallMap{}), {});
  ASSERT_FALSE(prepared.ok());
  EXPECT_THAT(prepared.error(), ::testing::StartsWith("map: "));
}

}  // namespace
}  // namespace psoloc
