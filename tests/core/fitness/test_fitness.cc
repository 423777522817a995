#include "core/fitness/fitness.h"

#include <gtest/gtest.h>

#include <vector>

namespace psoloc {
namespace {

WallMap box_room() {
  WallMap map;
  map.polygons.push_back({{0.0, 0.0}, {4.0, 0.0}, {4.0, 3.2}, {0.0, 3.2}});
  return map;
}

class FitnessTest : public ::testing::Test {
 protected:
  void SetUp() override {
    DistanceConfig config;
    config.mode = DistanceMode::kExactSegments;
    distance_ = std::move(make_nearest_wall_distance(map_, config)).value();
    space_ = make_search_space(map_);
  }
  Map map_ = box_room();
  std::unique_ptr<NearestWallDistance> distance_;
  std::unique_ptr<SearchSpace> space_;
};

TEST_F(FitnessTest, Eq3IsTheMeanNearestWallDistanceOnAHandComputedCase) {
  ScanFitness fitness(*distance_, space_.get(), {});
  // Robot at (1, 1, 0): these land at (2, 1), (1, 1.5) and (3.5, 1), whose nearest
  // walls are 1, 1 and 0.5 m away.
  fitness.set_points({{1.0f, 0.0f}, {0.0f, 0.5f}, {2.5f, 0.0f}});
  EXPECT_NEAR(fitness.evaluate(Pose2(1.0, 1.0, 0.0)), (1.0 + 1.0 + 0.5) / 3.0, 1e-6);
}

TEST_F(FitnessTest, RobustVariantTruncatesEachDistance) {
  FitnessConfig config;
  config.truncate_m = 0.75;
  ScanFitness fitness(*distance_, space_.get(), config);
  fitness.set_points({{1.0f, 0.0f}, {0.0f, 0.5f}, {2.5f, 0.0f}});
  EXPECT_NEAR(fitness.evaluate(Pose2(1.0, 1.0, 0.0)), (0.75 + 0.75 + 0.5) / 3.0, 1e-6);
}

TEST_F(FitnessTest, TrueWallPointsScoreZeroAndRotationMatters) {
  ScanFitness fitness(*distance_, space_.get(), {});
  // From (2, 1.6) facing +x the walls are 2 m ahead and 1.6 m to the left.
  fitness.set_points({{2.0f, 0.0f}, {0.0f, 1.6f}, {0.0f, -1.6f}});
  EXPECT_NEAR(fitness.evaluate(Pose2(2.0, 1.6, 0.0)), 0.0, 1e-6);
  EXPECT_GT(fitness.evaluate(Pose2(2.0, 1.6, 0.3)), 0.05);
}

TEST_F(FitnessTest, ResidualsAreEachPointsTruncatedDistanceAndAverageToTheFitness) {
  FitnessConfig config;
  config.truncate_m = 0.75;
  ScanFitness fitness(*distance_, space_.get(), config);
  fitness.set_points({{1.0f, 0.0f}, {0.0f, 0.5f}, {2.5f, 0.0f}});
  const Pose2 pose(1.0, 1.0, 0.0);
  const std::vector<float> residuals = fitness.residuals(pose);
  ASSERT_EQ(residuals.size(), 3u);
  EXPECT_NEAR(residuals[0], 0.75, 1e-6);  // 1 m to the wall, truncated
  EXPECT_NEAR(residuals[1], 0.75, 1e-6);
  EXPECT_NEAR(residuals[2], 0.5, 1e-6);
  EXPECT_NEAR((residuals[0] + residuals[1] + residuals[2]) / 3.0, fitness.evaluate(pose), 1e-6);
}

TEST_F(FitnessTest, PosesOutsideTheBuildingArePenalized) {
  FitnessConfig config;
  config.outside_penalty_m = 1.0;
  ScanFitness fitness(*distance_, space_.get(), config);
  fitness.set_points({{1.0f, 0.0f}});
  // (-1, 1) + (1, 0) lands on the wall x = 0, distance 0, but the robot is outside.
  EXPECT_NEAR(fitness.evaluate(Pose2(-1.0, 1.0, 0.0)), 1.0, 1e-6);
}

TEST_F(FitnessTest, SwarmEvaluationMatchesSingleEvaluations) {
  ScanFitness fitness(*distance_, space_.get(), {});
  fitness.set_points({{1.0f, 0.2f}, {-0.3f, 0.5f}, {2.5f, -1.0f}, {0.1f, 0.1f}});
  Eigen::Matrix3Xd poses(3, 5);
  poses << 1.0, 2.0, 0.5, 3.0, -1.0,  //
      1.0, 0.5, 2.0, 3.0, 1.0,        //
      0.0, 1.0, -2.0, 3.1, 0.5;
  std::vector<double> out(5);
  fitness.evaluate_swarm(poses, out);
  for (int k = 0; k < 5; ++k) {
    EXPECT_DOUBLE_EQ(out[static_cast<size_t>(k)],
                     fitness.evaluate(Pose2(poses(0, k), poses(1, k), poses(2, k))));
  }
}

TEST_F(FitnessTest, NoPointsIsInfinitelyBad) {
  ScanFitness fitness(*distance_, space_.get(), {});
  EXPECT_TRUE(std::isinf(fitness.evaluate(Pose2(1, 1, 0))));
}

}  // namespace
}  // namespace psoloc
