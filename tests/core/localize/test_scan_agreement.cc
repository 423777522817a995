// The fix rule's accuracy condition (scan_agreement.h): a rival that explains the
// latest scan better than the candidate by more than one observation may count
// contradicts it; one better by less, or worse, does not.

#include "core/localize/scan_agreement.h"

#include <gtest/gtest.h>

#include <cmath>

namespace psoloc {
namespace {

// The candidate's fit at which a rival fitting `rival_m` says `nats` against it in
// the set's evidence model (HypothesisSet::scan_evidence), found by bisection so
// the test follows the model rather than restating it.
double candidate_fit_for(const HypothesisSet& set, double rival_m, double nats) {
  double lo = rival_m;
  double hi = rival_m + 10.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (set.scan_evidence(mid, rival_m) > -nats ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

const TrackedHypothesis& at(const HypothesisSet& set, const Pose2& pose) {
  for (const TrackedHypothesis& h : set.hypotheses()) {
    if (h.pose.x == pose.x && h.pose.y == pose.y) return h;
  }
  ADD_FAILURE() << "no hypothesis at " << pose.x << ", " << pose.y;
  return set.hypotheses().front();
}

TEST(ScanAgreement, ARivalFittingTheScanBetterByMoreThanOneObservationContradicts) {
  const GlobalSearchConfig config;
  const double cap = config.observation_cap_nats();
  ASSERT_GT(cap, 0.0);
  const Pose2 candidate(1.0, 1.0, 0.0);
  const Pose2 rival(4.0, 1.0, 0.0);  // another basin
  const double rival_m = 0.07;
  HypothesisSet probe(config);
  const double limit_m = candidate_fit_for(probe, rival_m, cap);
  ASSERT_GT(limit_m, rival_m);
  for (const double factor : {1.05, 1.5}) {
    HypothesisSet set(config);
    set.add({{candidate, limit_m * factor}, {rival, rival_m}});
    ASSERT_EQ(set.size(), 2u);
    EXPECT_TRUE(scan_contradicts(set, at(set, candidate), config)) << factor;
    // The rival is the better explanation: nothing contradicts it.
    EXPECT_FALSE(scan_contradicts(set, at(set, rival), config)) << factor;
  }
  for (const double factor : {0.95, 0.5}) {
    HypothesisSet set(config);
    set.add({{candidate, rival_m + (limit_m - rival_m) * factor}, {rival, rival_m}});
    ASSERT_EQ(set.size(), 2u);
    EXPECT_FALSE(scan_contradicts(set, at(set, candidate), config)) << factor;
  }
}

TEST(ScanAgreement, ALoneHypothesisOrEqualTwinsAreNotContradicted) {
  const GlobalSearchConfig config;
  HypothesisSet alone(config);
  alone.add({{Pose2(1.0, 1.0, 0.0), 0.4}});
  ASSERT_EQ(alone.size(), 1u);
  EXPECT_FALSE(scan_contradicts(alone, alone.hypotheses().front(), config));
  // Twins that fit alike contradict neither: the scan cannot tell them apart, and
  // the dominance margin (not this rule) keeps them AMBIGUOUS.
  HypothesisSet twins(config);
  twins.add({{Pose2(1.0, 1.0, 0.0), 0.05}, {Pose2(6.0, 1.0, kPi), 0.05}});
  ASSERT_EQ(twins.size(), 2u);
  for (const TrackedHypothesis& h : twins.hypotheses()) {
    EXPECT_FALSE(scan_contradicts(twins, h, config));
  }
}

TEST(ScanAgreement, TheMarginFollowsTheConfiguredVerdict) {
  // One observation may count dominance_nats / evidence_min_scans: asking for more
  // observations per verdict makes each scan's say, and the tolerated
  // disagreement, smaller.
  GlobalSearchConfig few;
  few.evidence_min_scans = 2;
  GlobalSearchConfig many;
  many.evidence_min_scans = 6;
  EXPECT_GT(few.observation_cap_nats(), many.observation_cap_nats());
  HypothesisSet probe(few);
  const double rival_m = 0.07;
  // Between the two limits: contradicted under `many`, not under `few`.
  const double fit = 0.5 * (candidate_fit_for(probe, rival_m, few.observation_cap_nats()) +
                            candidate_fit_for(probe, rival_m, many.observation_cap_nats()));
  for (const GlobalSearchConfig* c : {&few, &many}) {
    HypothesisSet set(*c);
    set.add({{Pose2(1.0, 1.0, 0.0), fit}, {Pose2(4.0, 1.0, 0.0), rival_m}});
    ASSERT_EQ(set.size(), 2u);
    EXPECT_EQ(scan_contradicts(set, at(set, Pose2(1.0, 1.0, 0.0)), *c), c == &many);
  }
}

}  // namespace
}  // namespace psoloc
