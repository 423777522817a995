// HypothesisSet bookkeeping: merge, propagate, drop, dominance, the evidence model.

#include "core/localize/hypothesis_set.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <vector>

namespace psoloc {
namespace {

GlobalSearchConfig config() { return GlobalSearchConfig{}; }

// An observer that moves each hypothesis by the odometry and scores it with the
// fitness its id was given (ids are handed out 1, 2, ... in join order).
HypothesisSet::Observer moved_with(const Pose2& delta, const std::map<uint64_t, double>& fits) {
  return [delta, fits](const TrackedHypothesis& t) -> std::optional<Hypothesis> {
    const auto it = fits.find(t.id);
    if (it == fits.end()) return std::nullopt;  // "failed the ALM check"
    return Hypothesis{t.pose * delta, it->second};
  };
}

TEST(HypothesisSet, NewcomersInAKnownBasinMergeAndTheBestIsFirst) {
  HypothesisSet set(config());
  set.add({{Pose2(1.0, 1.0, 0.0), 0.02}, {Pose2(5.0, 1.0, 3.0), 0.02}});
  ASSERT_EQ(set.size(), 2u);
  // Within separation_m and separation_rad of the first: the same place.
  const std::vector<uint64_t> joined = set.add({{Pose2(1.1, 1.0, 0.05), 0.01}});
  EXPECT_TRUE(joined.empty());
  EXPECT_EQ(set.size(), 2u);
  // Two hypotheses that converged into one basin after an update are one.
  set.update([](const TrackedHypothesis&) -> std::optional<Hypothesis> {
    return Hypothesis{Pose2(2.0, 2.0, 0.0), 0.02};
  });
  EXPECT_EQ(set.size(), 1u);
}

TEST(HypothesisSet, PropagatesByTheOdometryAndCountsTheObservations) {
  HypothesisSet set(config());
  set.add({{Pose2(1.0, 1.0, kPi / 2), 0.02}});
  const Pose2 step(0.2, 0.0, 0.1);
  for (int i = 0; i < 3; ++i) set.update(moved_with(step, {{1, 0.02}}));
  const TrackedHypothesis& h = set.hypotheses().front();
  const Pose2 expected = Pose2(1.0, 1.0, kPi / 2) * step * step * step;
  EXPECT_NEAR(h.pose.x, expected.x, 1e-12);
  EXPECT_NEAR(h.pose.y, expected.y, 1e-12);
  // Joined on a first look (1), then three new views.
  EXPECT_NEAR(h.observations, 4.0, 1e-12);
  EXPECT_EQ(h.age_scans, 3);
  // A repeat of a view ages it but is no new observation.
  set.update(moved_with(Pose2(), {{1, 0.02}}), 0.0);
  EXPECT_EQ(set.hypotheses().front().age_scans, 4);
  EXPECT_NEAR(set.hypotheses().front().observations, 4.0, 1e-12);
  // Moving without a scan moves, but does not age.
  set.move(step);
  EXPECT_EQ(set.hypotheses().front().age_scans, 4);
}

TEST(HypothesisSet, RepeatedViewsNeitherAddEvidenceNorForgetIt) {
  // A twin whose map fits one view slightly worse must not fall behind by the
  // robot standing still: the same view a hundred times is one observation.
  const GlobalSearchConfig c = config();
  HypothesisSet set(c);
  set.add({{Pose2(1.0, 1.0, 0.0), 0.03}, {Pose2(5.0, 3.0, kPi), 0.03}});
  set.update(moved_with(Pose2(), {{1, 0.03}, {2, 0.035}}));
  const double after_one = set.find(2)->evidence;
  ASSERT_LT(after_one, 0.0);
  for (int i = 0; i < 100; ++i) set.update(moved_with(Pose2(), {{1, 0.03}, {2, 0.035}}), 0.0);
  EXPECT_NEAR(set.find(2)->evidence, after_one, 1e-12);
  EXPECT_EQ(set.dominant(), nullptr);
  // Half-new views count half: evidence and forgetting both.
  set.update(moved_with(Pose2(), {{1, 0.03}, {2, 0.035}}), 0.5);
  const double keep = std::pow(1.0 - 1.0 / c.evidence_window_scans, 0.5);
  EXPECT_NEAR(set.find(2)->evidence, keep * after_one + 0.5 * set.scan_evidence(0.035, 0.03),
              1e-12);
}

TEST(HypothesisSet, AHypothesisFailingTheCheckIsGone) {
  HypothesisSet set(config());
  set.add({{Pose2(1.0, 1.0, 0.0), 0.02}, {Pose2(5.0, 1.0, 3.0), 0.02}});
  set.update(moved_with(Pose2(), {{2, 0.02}}));
  ASSERT_EQ(set.size(), 1u);
  EXPECT_EQ(set.hypotheses().front().id, 2u);
}

TEST(HypothesisSet, EqualFitsNeverDominateHoweverLong) {
  // The symmetric room: both twins explain every scan (below the floor, and above
  // it with a little noise): no verdict, ever.
  HypothesisSet set(config());
  set.add({{Pose2(1.0, 1.0, 0.0), 0.005}, {Pose2(5.0, 3.0, kPi), 0.006}});
  for (int i = 0; i < 1000; ++i) {
    const double noise = 0.002 * std::sin(0.7 * i);  // +-5 % around 0.04 m
    set.update(moved_with(Pose2(), {{1, 0.04 + noise}, {2, 0.04 - noise}}));
    ASSERT_EQ(set.size(), 2u) << "scan " << i;
    ASSERT_EQ(set.dominant(), nullptr) << "scan " << i;
  }
  const std::vector<PoseHypothesis> report = set.report();
  ASSERT_EQ(report.size(), 2u);
  EXPECT_NEAR(report[0].share + report[1].share, 1.0, 1e-12);
  EXPECT_GT(report[1].share, 0.2);
}

TEST(HypothesisSet, AConsistentlyWorseFitLosesAfterTheMinimumScansThenIsDropped) {
  const GlobalSearchConfig c = config();
  HypothesisSet set(c);
  set.add({{Pose2(1.0, 1.0, 0.0), 0.03}, {Pose2(5.0, 3.0, kPi), 0.03}});
  int dominated_at = -1;
  int dropped_at = -1;
  for (int i = 1; i <= 60 && dropped_at < 0; ++i) {
    // Twice the residual: 5 * ln 2 = 3.5 nats, capped at ln(1000) / 3 per scan.
    set.update(moved_with(Pose2(), {{1, 0.03}, {2, 0.06}}));
    if (dominated_at < 0 && set.dominant() != nullptr) dominated_at = i;
    if (set.size() == 1) dropped_at = i;
  }
  // No fewer scans than evidence_min_scans decide, and not many more.
  EXPECT_GE(dominated_at, c.evidence_min_scans);
  EXPECT_LE(dominated_at, c.evidence_min_scans + 2);
  ASSERT_GT(dropped_at, dominated_at);
  EXPECT_EQ(set.hypotheses().front().id, 1u);
}

TEST(HypothesisSet, DominanceMarginIsTheConfiguredOdds) {
  GlobalSearchConfig c = config();
  c.evidence_min_scans = 1;  // one scan may decide here: the margin alone is tested
  c.evidence_window_scans = 1000000;
  HypothesisSet set(c);
  set.add({{Pose2(1.0, 1.0, 0.0), 0.03}, {Pose2(5.0, 3.0, kPi), 0.03}});
  // A fit ratio giving just under the margin, then just over it (the floor adds
  // to both residual scales).
  const double floor = c.evidence_floor_m;
  const auto worse = [floor](double ratio) { return (0.03 + floor) * ratio - floor; };
  const double under = std::exp(0.99 * c.dominance_nats / c.evidence_beams);
  set.update(moved_with(Pose2(), {{1, 0.03}, {2, worse(under)}}));
  EXPECT_EQ(set.dominant(), nullptr);
  EXPECT_NEAR(set.hypotheses()[1].evidence, -0.99 * c.dominance_nats, 1e-6);
  set.update(moved_with(Pose2(), {{1, 0.03}, {2, worse(std::exp(0.02))}}));
  ASSERT_NE(set.dominant(), nullptr);
  EXPECT_EQ(set.dominant()->id, 1u);
}

TEST(HypothesisSet, OldEvidenceIsForgottenSoTheSetDoesNotFreeze) {
  const GlobalSearchConfig c = config();
  HypothesisSet set(c);
  set.add({{Pose2(1.0, 1.0, 0.0), 0.03}, {Pose2(5.0, 3.0, kPi), 0.03}});
  // Hypothesis 2 falls behind (not dropped), then the scans turn in its favour.
  for (int i = 0; i < 3; ++i) set.update(moved_with(Pose2(), {{1, 0.03}, {2, 0.06}}));
  ASSERT_EQ(set.size(), 2u);
  int leads_after = -1;
  for (int i = 1; i <= 20; ++i) {
    set.update(moved_with(Pose2(), {{1, 0.06}, {2, 0.03}}));
    if (set.hypotheses().front().id == 2u) {
      leads_after = i;
      break;
    }
  }
  EXPECT_GT(leads_after, 0);
  EXPECT_LE(leads_after, 4);
}

// Residuals of 60 scan points: every point 2 cm from its wall, plus `add` on the
// first `points` of them.
std::vector<float> residuals_with(int points, float add) {
  std::vector<float> r(60, 0.02F);
  for (int i = 0; i < points; ++i) r[static_cast<size_t>(i)] += add;
  return r;
}

// Each hypothesis' residuals by its side of the map (x < 3: place A, else B), as
// the test's current scan gives them.
HypothesisSet::Residuals residuals_by_place(const std::vector<float>& a,
                                            const std::vector<float>& b) {
  return [a, b](const TrackedHypothesis& t) { return t.pose.x < 3.0 ? a : b; };
}

TEST(HypothesisSet, WhatTellingPointsToldIsHeldWhileNoPointTellsThePlacesApart) {
  // The door corridor: a feature only one place has (its chamfered end, seen by 5
  // of 60 points) puts the truth ahead; then the robot drives back past identical
  // doors, where both places explain every point alike.
  const GlobalSearchConfig c = config();
  const std::vector<float> plain = residuals_with(0, 0.0F);
  HypothesisSet set(c);
  set.add({{Pose2(1.0, 1.0, 0.0), 0.03}, {Pose2(5.0, 3.0, kPi), 0.03}}, 0.0, nullptr,
          residuals_by_place(plain, plain));
  const auto feature = residuals_by_place(plain, residuals_with(5, 0.20F));
  for (int i = 0; i < 3; ++i)
    set.update(moved_with(Pose2(), {{1, 0.03}, {2, 0.045}}), 1.0, feature);
  const double lead = set.find(2)->evidence;
  ASSERT_LT(lead, -1.0);
  const auto alike = residuals_by_place(plain, plain);
  for (int i = 0; i < 100; ++i) set.update(moved_with(Pose2(), {{1, 0.03}, {2, 0.03}}), 1.0, alike);
  EXPECT_NEAR(set.find(2)->evidence, lead, 1e-12) << "nothing said against it: held";

  // A worse whole-scan fit with no point telling the places apart (every point
  // 1 cm worse, within the floor) is forgotten on every new view, as before.
  HypothesisSet fits(c);
  fits.add({{Pose2(1.0, 1.0, 0.0), 0.03}, {Pose2(5.0, 3.0, kPi), 0.03}}, 0.0, nullptr, alike);
  const auto uniformly_worse = residuals_by_place(plain, residuals_with(60, 0.01F));
  for (int i = 0; i < 3; ++i) {
    fits.update(moved_with(Pose2(), {{1, 0.02}, {2, 0.03}}), 1.0, uniformly_worse);
  }
  const double fit_lead = fits.find(2)->evidence;
  ASSERT_LT(fit_lead, -1.0);
  for (int i = 0; i < 100; ++i)
    fits.update(moved_with(Pose2(), {{1, 0.03}, {2, 0.03}}), 1.0, alike);
  const double keep = 1.0 - 1.0 / c.evidence_window_scans;
  EXPECT_NEAR(fits.find(2)->evidence, std::pow(keep, 100) * fit_lead, 1e-12);
}

TEST(HypothesisSet, TellingPointsThatSplitBothWaysNeverDominate) {
  // The symmetric room with a jittering fit: at random, now one place's points
  // miss a corner (and its whole fit is a little worse), now the other's, and on
  // half the scans neither's. What such points tell is forgotten on each scan
  // they appear on, the same whichever place leads: counted as held when it was
  // for the leader but as fading when against it, it made a ratchet that carried
  // the first leader to a verdict.
  HypothesisSet set(config());
  const std::vector<float> plain = residuals_with(0, 0.0F);
  set.add({{Pose2(1.0, 1.0, 0.0), 0.03}, {Pose2(5.0, 3.0, kPi), 0.03}}, 0.0, nullptr,
          residuals_by_place(plain, plain));
  const std::vector<float> corner = residuals_with(4, 0.035F);
  const double worse = 0.03 + 0.035 * 4 / 60;
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> which(0, 3);  // 0: A misses, 1: B misses, else neither
  for (int i = 0; i < 1000; ++i) {
    const int w = which(rng);
    const auto seen = w == 0   ? residuals_by_place(corner, plain)
                      : w == 1 ? residuals_by_place(plain, corner)
                               : residuals_by_place(plain, plain);
    set.update(moved_with(Pose2(), {{1, w == 0 ? worse : 0.03}, {2, w == 1 ? worse : 0.03}}), 1.0,
               seen);
    ASSERT_EQ(set.size(), 2u) << "scan " << i;
    ASSERT_EQ(set.dominant(), nullptr) << "scan " << i;
  }
}

TEST(HypothesisSet, AHandicappedRivalMustOutFitTheTrack) {
  const GlobalSearchConfig c = config();
  HypothesisSet set(c);
  const uint64_t track = set.add({{Pose2(1.0, 1.0, 0.0), 0.04}}).front();
  // A rival that fits worse than the track does not join behind its history; one
  // that fits as well joins drop_nats behind and stays dominated while it only
  // matches the track.
  EXPECT_TRUE(set.add({{Pose2(5.0, 3.0, kPi), 0.05}}, c.drop_nats).empty());
  const std::vector<uint64_t> rival = set.add({{Pose2(5.0, 3.0, kPi), 0.04}}, c.drop_nats);
  ASSERT_EQ(rival.size(), 1u);
  for (int i = 0; i < 200; ++i) {
    set.update(moved_with(Pose2(), {{track, 0.04}, {rival.front(), 0.04}}));
    ASSERT_NE(set.dominant(), nullptr) << "scan " << i;
    ASSERT_EQ(set.dominant()->id, track);
  }
  // A rival that explains the scans clearly better takes the track's dominance
  // away within a few scans.
  int lost_at = -1;
  for (int i = 1; i <= 10; ++i) {
    set.update(moved_with(Pose2(), {{track, 0.12}, {rival.front(), 0.04}}));
    if (set.dominant() == nullptr || set.dominant()->id != track) {
      lost_at = i;
      break;
    }
  }
  EXPECT_GT(lost_at, 0);
  EXPECT_LE(lost_at, 2 * c.evidence_min_scans);
}

TEST(HypothesisSet, FitsBelowTheFloorDifferLittleButFeaturesStillCount) {
  // The floor adds to the residual scale (it used to clip it, which made every fit
  // below it equal: a near-perfect best against a twin that misses a small feature
  // gave no evidence at +-1 % LIDAR noise).
  const GlobalSearchConfig c = config();
  HypothesisSet set(c);
  const double floor = c.evidence_floor_m;
  // A near-perfect best (0.001 m) does not make a 0.003 m twin three times worse.
  EXPECT_GT(set.scan_evidence(0.003, 0.001), -0.5);
  EXPECT_LT(set.scan_evidence(0.003, 0.001), 0.0);
  // A feature a few beams miss (+2 cm mean) counts, below the floor as above it.
  EXPECT_LT(set.scan_evidence(0.025, 0.005), -1.0);
  EXPECT_NEAR(set.scan_evidence(0.06, 0.03),
              -c.evidence_beams * std::log((0.06 + floor) / (0.03 + floor)), 1e-12);
  EXPECT_EQ(set.scan_evidence(0.02, 0.02), 0.0);
}

TEST(HypothesisSet, ANewcomerJoinsWithWhatItWouldHaveSeenBefore) {
  // The next identical door of a corridor explains the latest scan as well as the
  // leader, but not the scans before it: it joins that far behind, or not at all.
  const GlobalSearchConfig c = config();
  HypothesisSet set(c);
  set.add({{Pose2(1.0, 1.0, 0.0), 0.02}});
  const auto past = [](double nats) { return [nats](const Hypothesis&) { return nats; }; };
  const std::vector<uint64_t> behind = set.add({{Pose2(4.0, 1.0, 0.0), 0.02}}, 0.0, past(-5.0));
  ASSERT_EQ(behind.size(), 1u);
  EXPECT_NEAR(set.find(behind.front())->evidence, -5.0, 1e-12);
  EXPECT_EQ(set.dominant(), nullptr) << "5 nats behind is within the 1000:1 margin";
  const std::vector<uint64_t> gone =
      set.add({{Pose2(7.0, 1.0, 0.0), 0.02}}, 0.0, past(-c.drop_nats - 1.0));
  EXPECT_TRUE(gone.empty());
  EXPECT_EQ(set.size(), 2u);
}

TEST(HypothesisSet, PastEvidenceIsForgottenCappedAndNeverPositive) {
  const GlobalSearchConfig c = config();
  HypothesisSet set(c);
  const double keep = 1.0 - 1.0 / c.evidence_window_scans;
  const double cap = c.dominance_nats / c.evidence_min_scans;
  // As good as the best on every earlier scan: level with it.
  EXPECT_EQ(set.past_evidence({{0.02, 0.02}, {0.01, 0.02}}), 0.0);
  // One scan before the latest, a worse fit: that scan's evidence, forgotten once.
  ASSERT_GT(set.scan_evidence(0.03, 0.02), -cap);
  EXPECT_NEAR(set.past_evidence({{0.03, 0.02}}), keep * set.scan_evidence(0.03, 0.02), 1e-12);
  // Beyond the cap, the cap (as update() does).
  EXPECT_NEAR(set.past_evidence({{0.5, 0.02}}), -keep * cap, 1e-12);
  // An unexplained scan (infinite fit) costs the cap; a scan without a fit nothing.
  EXPECT_NEAR(set.past_evidence({{std::numeric_limits<double>::infinity(), 0.02},
                                 {0.02, std::numeric_limits<double>::quiet_NaN()}}),
              -keep * cap, 1e-12);
  // After a repeated view (novelty 0) nothing is forgotten by it, and a past scan
  // counts by its own novelty.
  set.update([](const TrackedHypothesis&) { return std::optional<Hypothesis>(); }, 0.0);
  EXPECT_NEAR(set.past_evidence({{0.03, 0.02, 0.5}}), 0.5 * set.scan_evidence(0.03, 0.02), 1e-12);
  // Enough history for the forgetting weights to fall below 5 %.
  const size_t n = set.history_scans();
  EXPECT_LT(std::pow(keep, static_cast<double>(n)), 0.05);
  EXPECT_GE(std::pow(keep, static_cast<double>(n - 1)), 0.05);
}

TEST(HypothesisSet, ReportSharesSumToOneBestFirst) {
  HypothesisSet set(config());
  set.add(
      {{Pose2(1.0, 1.0, 0.0), 0.03}, {Pose2(5.0, 3.0, kPi), 0.04}, {Pose2(3.0, 1.0, 1.0), 0.05}});
  const std::vector<PoseHypothesis> report = set.report();
  ASSERT_EQ(report.size(), 3u);
  double total = 0.0;
  for (size_t i = 0; i < report.size(); ++i) {
    total += report[i].share;
    if (i > 0) {
      EXPECT_LE(report[i].evidence, report[i - 1].evidence);
    }
  }
  EXPECT_NEAR(total, 1.0, 1e-12);
  EXPECT_EQ(report[0].evidence, 0.0);
}

}  // namespace
}  // namespace psoloc
