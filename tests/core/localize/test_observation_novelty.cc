// ObservationNovelty: a repeated view is no new observation; a new viewpoint is.

#include "core/localize/observation_novelty.h"

#include <gtest/gtest.h>

#include <vector>

#include "core/geometry/angle.h"

namespace psoloc {
namespace {

// A wall 2 m ahead, seen as points 5 cm apart across 4 m.
std::vector<Eigen::Vector2f> wall_ahead() {
  std::vector<Eigen::Vector2f> points;
  for (int i = -40; i < 40; ++i) {
    points.emplace_back(2.03f, 0.025f + 0.05f * static_cast<float>(i));
  }
  return points;
}

TEST(ObservationNovelty, AFirstLookIsNewAndARepeatIsNot) {
  ObservationNovelty novelty(0.1, 50);
  EXPECT_DOUBLE_EQ(novelty.observe(wall_ahead(), Pose2()), 1.0);
  for (int i = 0; i < 20; ++i) EXPECT_DOUBLE_EQ(novelty.observe(wall_ahead(), Pose2()), 0.0);
}

TEST(ObservationNovelty, ANewViewpointIsNewAndCreepingIsLittle) {
  ObservationNovelty novelty(0.1, 50);
  novelty.observe(wall_ahead(), Pose2());
  // 1 m on: a new viewpoint.
  EXPECT_DOUBLE_EQ(novelty.observe(wall_ahead(), Pose2(1.0, 0.0, 0.0)), 1.0);
  // 1 cm on: a tenth of one.
  EXPECT_NEAR(novelty.observe(wall_ahead(), Pose2(0.01, 0.0, 0.0)), 0.1, 1e-6);
  // Back where it was a scan ago: nothing new.
  EXPECT_NEAR(novelty.observe(wall_ahead(), Pose2(-0.01, 0.0, 0.0)), 0.0, 1e-6);
}

TEST(ObservationNovelty, ATurnMovesTheViewByTheMedianRange) {
  ObservationNovelty novelty(0.1, 50);
  novelty.observe(wall_ahead(), Pose2());
  // 1 deg in place with the wall ~2 m off: its points move ~3.5 cm, a third of a cell.
  const double turned = novelty.observe(wall_ahead(), Pose2(0.0, 0.0, deg_to_rad(1.0)));
  EXPECT_GT(turned, 0.3);
  EXPECT_LT(turned, 0.45);
  // A quarter turn: a new view.
  EXPECT_DOUBLE_EQ(novelty.observe(wall_ahead(), Pose2(0.0, 0.0, kPi / 2)), 1.0);
}

TEST(ObservationNovelty, AViewOlderThanTheMemoryIsNewAgain) {
  ObservationNovelty novelty(0.1, 3);
  novelty.observe(wall_ahead(), Pose2());
  const Pose2 away(5.0, 0.0, 0.0);
  const Pose2 back(-15.0, 0.0, 0.0);
  for (int i = 0; i < 3; ++i) novelty.observe(wall_ahead(), away);
  EXPECT_DOUBLE_EQ(novelty.observe(wall_ahead(), back), 1.0);
}

TEST(ObservationNovelty, NoPointsNoInformationAndResetForgets) {
  ObservationNovelty novelty(0.1, 50);
  EXPECT_DOUBLE_EQ(novelty.observe({}, Pose2()), 0.0);
  novelty.observe(wall_ahead(), Pose2());
  novelty.reset();
  EXPECT_DOUBLE_EQ(novelty.observe(wall_ahead(), Pose2()), 1.0);
}

}  // namespace
}  // namespace psoloc
