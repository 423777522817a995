#include "core/localize/alm_check.h"

#include <gtest/gtest.h>

#include <optional>
#include <vector>

namespace psoloc {
namespace {

TEST(AlmCheck, AcceptsMotionThatAgreesWithOdometry) {
  AlmConfig config;
  const Pose2 previous(1.0, 1.0, 0.5);
  const Pose2 odometry(0.3, 0.05, 0.2);
  const Pose2 current = previous * odometry * Pose2(0.05, -0.05, 0.05);  // small slip
  const AlmCheckResult r = check_motion(previous, current, odometry, config);
  EXPECT_TRUE(r.passed);
  EXPECT_NEAR(r.translation_error_m, std::hypot(0.05, 0.05), 0.02);
}

TEST(AlmCheck, RejectsWhenEitherMarginFails) {
  AlmConfig config;
  const Pose2 previous(1.0, 1.0, 0.0);
  const Pose2 odometry(0.3, 0.0, 0.0);
  // 20 cm off in translation only.
  EXPECT_FALSE(check_motion(previous, previous * Pose2(0.5, 0.0, 0.0), odometry, config).passed);
  // 20 deg off in rotation only.
  EXPECT_FALSE(
      check_motion(previous, previous * Pose2(0.3, 0.0, deg_to_rad(20)), odometry, config).passed);
}

TEST(AlmCheck, Se2CatchesADirectionErrorTheMagnitudeFormMisses) {
  // A trap that moved the right distance but sideways: the paper's magnitude-only
  // check cannot see it, the SE(2) check can.
  AlmConfig se2;
  AlmConfig magnitude;
  magnitude.check = AlmCheck::kMagnitude;
  const Pose2 previous(2.0, 1.0, 0.0);
  const Pose2 odometry(0.4, 0.0, 0.0);
  const Pose2 sideways = previous * Pose2(0.0, 0.4, 0.0);
  EXPECT_FALSE(check_motion(previous, sideways, odometry, se2).passed);
  EXPECT_TRUE(check_motion(previous, sideways, odometry, magnitude).passed);
}

TEST(AlmCheck, MarginsAreConfigurable) {
  AlmConfig config;
  config.max_translation_error_m = 0.05;
  const Pose2 previous;
  EXPECT_FALSE(check_motion(previous, Pose2(0.38, 0, 0), Pose2(0.3, 0, 0), config).passed);
  config.max_translation_error_m = 0.10;
  EXPECT_TRUE(check_motion(previous, Pose2(0.38, 0, 0), Pose2(0.3, 0, 0), config).passed);
}

// A room with a half-turn look-alike: the pair (truth, truth * motion) and its
// image under the half turn (twin, twin * motion) both agree with the odometry;
// only the fitness tells them apart.
struct TwinPairs {
  Pose2 motion{0.3, 0.0, deg_to_rad(10.0)};
  Pose2 truth{0.7, 1.25, kPi};
  Pose2 half_turn{4.0, 3.2, kPi};  // (x, y) -> (4 - x, 3.2 - y), heading + pi
  Hypothesis truth_first{truth, 0.025};
  Hypothesis truth_second{truth * motion, 0.027};
  Hypothesis twin_first{half_turn * truth, 0.065};
  Hypothesis twin_second{half_turn * truth * motion, 0.066};
};

TEST(BestConsistentPair, PicksTheBestFittingConsistentPairAmongTheMinima) {
  const TwinPairs w;
  AlmConfig config;
  const std::vector<Hypothesis> first = {w.twin_first, w.truth_first};
  const std::vector<Hypothesis> second = {w.twin_second, w.truth_second};
  const std::optional<PosePair> pair = best_consistent_pair(first, second, w.motion, config);
  ASSERT_TRUE(pair.has_value());
  EXPECT_NEAR(pair->first.pose.x, w.truth.x, 1e-9);
  EXPECT_NEAR(pair->mean_fitness(), 0.026, 1e-12);
  // The twin pair alone is consistent too (that is the trap).
  const auto twins = best_consistent_pair({w.twin_first}, {w.twin_second}, w.motion, config);
  ASSERT_TRUE(twins.has_value());
  EXPECT_NEAR(twins->first.pose.x, 4.0 - w.truth.x, 1e-9);
  // A mixed pair (truth then twin) is not.
  EXPECT_FALSE(best_consistent_pair({w.truth_first}, {w.twin_second}, w.motion, config));
  EXPECT_FALSE(best_consistent_pair({}, {w.twin_second}, w.motion, config));
}

TEST(PairAcceptance, WithoutTheGateTheFirstConsistentPairIsAccepted) {
  const TwinPairs w;
  AlmConfig config;  // pair_fitness_gate_m = 0: the paper
  PairAcceptance acceptance(config);
  EXPECT_FALSE(acceptance.offer(std::nullopt));
  const auto accepted = acceptance.offer(PosePair{w.twin_first, w.twin_second});
  ASSERT_TRUE(accepted.has_value());
  EXPECT_NEAR(accepted->first.pose.x, w.twin_first.pose.x, 1e-12);
}

TEST(PairAcceptance, GateHoldsATwinPairUntilABetterPairOrTheRepeatsRunOut) {
  const TwinPairs w;
  AlmConfig config;
  config.pair_fitness_gate_m = 0.04;
  config.gate_repeats = 2;
  {
    // The twin is held; a later repeat finds the truth below the gate: accepted at once.
    PairAcceptance acceptance(config);
    EXPECT_FALSE(acceptance.offer(PosePair{w.twin_first, w.twin_second}));
    ASSERT_TRUE(acceptance.held().has_value());
    const auto accepted = acceptance.offer(PosePair{w.truth_first, w.truth_second});
    ASSERT_TRUE(accepted.has_value());
    EXPECT_NEAR(accepted->first.pose.x, w.truth.x, 1e-12);
  }
  {
    // Nothing better within gate_repeats more repeats: the best held pair is accepted.
    PairAcceptance acceptance(config);
    const PosePair worse{{w.twin_first.pose, 0.09}, {w.twin_second.pose, 0.09}};
    EXPECT_FALSE(acceptance.offer(worse));
    EXPECT_FALSE(acceptance.offer(PosePair{w.twin_first, w.twin_second}));
    const auto accepted = acceptance.offer(std::nullopt);
    ASSERT_TRUE(accepted.has_value());
    EXPECT_NEAR(accepted->mean_fitness(), 0.0655, 1e-12);
  }
  {
    // Repeats before any consistent pair do not count against the gate.
    PairAcceptance acceptance(config);
    for (int k = 0; k < 5; ++k) EXPECT_FALSE(acceptance.offer(std::nullopt));
    EXPECT_FALSE(acceptance.offer(PosePair{w.twin_first, w.twin_second}));
    EXPECT_FALSE(acceptance.offer(std::nullopt));
    EXPECT_TRUE(acceptance.offer(std::nullopt).has_value());
  }
}

}  // namespace
}  // namespace psoloc
