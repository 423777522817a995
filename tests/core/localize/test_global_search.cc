// global_search: one building-scale search for one scan.

#include "core/localize/global_search.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/config/config_validation.h"
#include "core/distance/nearest_wall_distance.h"
#include "core/localize/localizer_config.h"
#include "core/scan/beam_selection.h"
#include "core/sim/lidar_layout.h"
#include "core/sim/lidar_simulator.h"
#include "tests/support/building_maps.h"
#include "tests/support/pose_matchers.h"

namespace psoloc {
namespace {

struct Fixture {
  Map map = Map(::psoloc::testing::multi_room_building());
  LocalizerConfig config = default_preset();
  std::unique_ptr<NearestWallDistance> distance;
  std::unique_ptr<SearchSpace> space;
  std::unique_ptr<Optimizer> swarm;

  Fixture() {
    distance = std::move(make_nearest_wall_distance(map, config.distance)).value();
    space = make_search_space(map);
    swarm = std::move(make_global_optimizer(config.optimizer, config.global, *space)).value();
  }
  GlobalSearchResult search(const Pose2& truth, uint64_t seed) const {
    const Scan scan = simulate_scan(RayWorld::from_walls(std::get<WallMap>(map)), truth,
                                    flaser180_lidar_layout());
    FitnessConfig wide = config.fitness;
    wide.truncate_m = config.global.search_truncate_m;
    ScanFitness search_fitness(*distance, space.get(), wide);
    BeamSelection beams = config.beams;
    beams.max_beams_per_laser = config.global.beams;
    search_fitness.set_points(select_wall_points(scan, beams));
    ScanFitness refine_fitness(*distance, space.get(), config.fitness);
    refine_fitness.set_points(select_wall_points(scan, config.beams));
    return global_search(search_fitness, refine_fitness, *space, *swarm, config.global, seed);
  }
};

TEST(GlobalSearch, TheTruePoseIsAmongTheHypothesesAcrossTheBuilding) {
  const Fixture f;
  const Pose2 truths[] = {{3.0, 3.0, 0.2}, {14.0, 5.0, 1.6}, {24.0, 17.0, -2.5}, {27.0, 4.0, 3.0}};
  uint64_t seed = 10;
  for (const Pose2& truth : truths) {
    const GlobalSearchResult r = f.search(truth, seed++);
    ASSERT_FALSE(r.hypotheses.empty());
    bool found = false;
    for (const Hypothesis& h : r.hypotheses) {
      found = found || (std::hypot(h.pose.x - truth.x, h.pose.y - truth.y) < 0.1 &&
                        std::abs(angle_diff(h.pose.theta, truth.theta)) < 0.03);
    }
    EXPECT_TRUE(found) << "truth (" << truth.x << ", " << truth.y << ", " << truth.theta
                       << "), best (" << r.hypotheses.front().pose.x << ", "
                       << r.hypotheses.front().pose.y << ", " << r.hypotheses.front().pose.theta
                       << ")";
    // Best first, and no more than asked for.
    EXPECT_LE(static_cast<int>(r.hypotheses.size()), f.config.global.new_hypotheses_per_search);
    for (size_t i = 1; i < r.hypotheses.size(); ++i) {
      EXPECT_LE(r.hypotheses[i - 1].fitness, r.hypotheses[i].fitness);
    }
    EXPECT_GE(r.evaluations, f.config.global.seed_samples);
  }
}

TEST(GlobalSearch, SameSeedSameHypotheses) {
  const Fixture f;
  const GlobalSearchResult a = f.search(Pose2(14.0, 5.0, 1.6), 3);
  const GlobalSearchResult b = f.search(Pose2(14.0, 5.0, 1.6), 3);
  ASSERT_EQ(a.hypotheses.size(), b.hypotheses.size());
  for (size_t i = 0; i < a.hypotheses.size(); ++i) {
    EXPECT_EQ(a.hypotheses[i].pose, b.hypotheses[i].pose);
  }
}

TEST(GlobalSearch, AScanWithNoPointsGivesNoHypotheses) {
  const Fixture f;
  ScanFitness empty(*f.distance, f.space.get(), f.config.fitness);
  const GlobalSearchResult r = global_search(empty, empty, *f.space, *f.swarm, f.config.global, 1);
  EXPECT_TRUE(r.hypotheses.empty());
  EXPECT_EQ(r.evaluations, 0);
}

TEST(GlobalSearchConfig, ValidateNamesTheField) {
  LocalizerConfig config = default_preset();
  EXPECT_TRUE(validate(config).ok());
  config.global.copies_per_seed = 0;
  EXPECT_THAT(validate(config).error(), ::testing::HasSubstr("global.copies_per_seed"));
  config = default_preset();
  config.global.drop_nats = config.global.dominance_nats - 1.0;
  EXPECT_THAT(validate(config).error(), ::testing::HasSubstr("global.drop_nats"));
  EXPECT_FALSE(parse_global_tracker("x").ok());
  EXPECT_EQ(to_string(*parse_global_tracker("mcl")), "mcl");
}

}  // namespace
}  // namespace psoloc
