#include "core/localize/scan_evidence.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <vector>

namespace psoloc {
namespace {

double mean(const std::vector<float>& v) {  // the fit on these points
  return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

// Sixty points at 3 cm from a wall under both places, except `telling` of them,
// 40 cm off under the place and 3 cm under the reference.
struct Pair {
  std::vector<float> place;
  std::vector<float> reference;
};
Pair sixty_points(int telling) {
  Pair p{std::vector<float>(60, 0.03f), std::vector<float>(60, 0.03f)};
  for (int i = 0; i < telling; ++i) p.place[static_cast<size_t>(i)] = 0.4f;
  return p;
}

double evidence(const GlobalSearchConfig& c, const Pair& p) {
  return scan_evidence(c, mean(p.place), p.place, mean(p.reference), p.reference);
}

TEST(ScanEvidence, AWallTwoPointsSeeIsWorthAWholeResidualNotItsShareOfTheScan) {
  // The door corridor's chamfered end against its half-turn twin: two of sixty
  // points. Averaged into the scan it moved the fit by 1.2 cm (0.9 nats); as one
  // wall one place sees and the other does not, one whole residual more.
  const GlobalSearchConfig c;
  const Pair p = sixty_points(2);
  const double whole = fit_evidence(c, mean(p.place), mean(p.reference));
  const double share = c.evidence_beams * 2.0 / 60.0;
  const double wall = std::log((0.4 + c.evidence_floor_m) / (0.03 + c.evidence_floor_m));
  EXPECT_NEAR(evidence(c, p), whole - (1.0 - share) * wall, 1e-5);
  EXPECT_LT(evidence(c, p), whole - 1.5);
}

TEST(ScanEvidence, PlacesMostPointsTellApartCompareByTheWholeScan) {
  // 12 telling points are the scan's share of one residual already (5 of 60 x 12).
  const GlobalSearchConfig c;
  for (int telling : {12, 30, 60}) {
    const Pair p = sixty_points(telling);
    EXPECT_NEAR(evidence(c, p), fit_evidence(c, mean(p.place), mean(p.reference)), 1e-9)
        << telling << " telling points";
  }
}

TEST(ScanEvidence, OnePointAloneTellsNothingMore) {
  // One point fits anything (a beam end at a door jamb): only its share counts.
  const GlobalSearchConfig c;
  const Pair p = sixty_points(1);
  EXPECT_NEAR(evidence(c, p), fit_evidence(c, mean(p.place), mean(p.reference)), 1e-9);
}

TEST(ScanEvidence, ADissentingPointDoesNotSilenceAWall) {
  // The door corridor at +-5 %: three chamfer points for one place and a noisy
  // beam at the chamfer's edge for the other. The wall is what most of its points
  // say (their median), not a vote every point must join.
  const GlobalSearchConfig c;
  Pair p = sixty_points(3);
  p.reference[20] = 0.1f;  // one telling point favours the place, mildly
  const double whole = fit_evidence(c, mean(p.place), mean(p.reference));
  const double share = c.evidence_beams * 4.0 / 60.0;
  // Of the four log ratios (three of ln(0.43 / 0.06), one of ln(0.06 / 0.13)) the
  // middle two are the first.
  const double wall = std::log((0.4 + c.evidence_floor_m) / (0.03 + c.evidence_floor_m));
  EXPECT_NEAR(evidence(c, p), whole - (1.0 - share) * wall, 1e-5);
}

TEST(ScanEvidence, PointsThatScatterBothWaysAreNoiseNotAWall) {
  // Far beams at +-5 %: both places have walls near them, at different distances,
  // and the noise puts some points nearer one place's, some nearer the other's.
  const GlobalSearchConfig c;
  Pair p = sixty_points(3);
  for (size_t i = 20; i < 23; ++i) p.reference[i] = 0.4f;  // three for the place
  EXPECT_NEAR(evidence(c, p), fit_evidence(c, mean(p.place), mean(p.reference)), 1e-9);
}

TEST(ScanEvidence, AFarPointsResidualsAreComparedAtItsNoiseScale) {
  // A scan whose residuals grow with range (+-5 %: 1 cm at 1 m, 10 cm at 8 m) and
  // two telling points 2 cm from one place's wall and 15 cm from the other's. Near
  // the robot that is a wall one place sees; 8 m out it is within the noise, and
  // worth much less than the fixed floor made it.
  const GlobalSearchConfig c;
  std::vector<float> ranges(60);
  Pair p{std::vector<float>(60), std::vector<float>(60)};
  for (size_t i = 0; i < 60; ++i) {
    ranges[i] = 1.0f + 7.0f * static_cast<float>(i) / 59.0f;
    p.place[i] = p.reference[i] = 0.0125f * ranges[i] * static_cast<float>(i % 2);
  }
  auto with_two_telling_at = [&](size_t i) {
    Pair q = p;
    q.place[i] = q.place[i + 2] = 0.15f;
    q.reference[i] = q.reference[i + 2] = 0.02f;
    return scan_evidence(c, mean(q.place), q.place, mean(q.reference), q.reference, ranges) -
           fit_evidence(c, mean(q.place), mean(q.reference));
  };
  const double near = with_two_telling_at(0);
  const double far = with_two_telling_at(56);
  RecordProperty("near_wall_nats", std::to_string(near));
  RecordProperty("far_wall_nats", std::to_string(far));
  EXPECT_LT(near, -0.9);       // near the fixed floor's ln(0.18 / 0.05) x (1 - share)
  EXPECT_GT(far, 0.5 * near);  // far: at most half of that
  EXPECT_LT(far, 0.0);
}

TEST(ScanEvidence, FreeRaysTellPlacesApartButDoNotSetTheNoiseScale) {
  // Sixty wall points whose residuals grow with range (+-5 %) and twenty free rays
  // 8 m long (no wall within the usable range) after them. Two of the rays end
  // 0.4 m behind a wall of the place's map: it is contradicted there.
  const GlobalSearchConfig c;
  const size_t walls = 60;
  std::vector<float> ranges(walls + 20, 8.0f);
  Pair p{std::vector<float>(ranges.size(), 0.0f), std::vector<float>(ranges.size(), 0.0f)};
  for (size_t i = 0; i < walls; ++i) {
    ranges[i] = 1.0f + 7.0f * static_cast<float>(i) / 59.0f;
    p.place[i] = p.reference[i] = 0.0125f * ranges[i] * static_cast<float>(i % 2);
  }
  const double fit_m = mean(std::vector<float>(p.place.begin(), p.place.begin() + walls));
  auto evidence_of = [&](const Pair& q) {
    return scan_evidence(c, fit_m, q.place, fit_m, q.reference, ranges, walls);
  };
  EXPECT_EQ(evidence_of(p), 0.0);
  Pair cut_short = p;
  cut_short.place[walls + 3] = cut_short.place[walls + 4] = 0.4f;
  const double against = evidence_of(cut_short);
  EXPECT_LT(against, -0.1);
  // A ray's residual is 0 wherever the map agrees: were the rays fitted with the
  // wall points, the 8 m scale would shrink to the floor and the same two rays say
  // more. Rays the two places agree on do not move it, whatever their residual.
  Pair agreed = cut_short;
  for (size_t i = walls + 10; i < ranges.size(); ++i) agreed.place[i] = agreed.reference[i] = 0.3f;
  EXPECT_EQ(evidence_of(agreed), against);
  EXPECT_LT(scan_evidence(c, fit_m, cut_short.place, fit_m, cut_short.reference, ranges), against);
}

TEST(ScanEvidence, DifferencesWithinTheFloorTellNothingMore) {
  const GlobalSearchConfig c;
  Pair p = sixty_points(0);
  for (size_t i = 0; i < 10; ++i)
    p.place[i] = 0.03f + 0.9f * static_cast<float>(c.evidence_floor_m);
  EXPECT_NEAR(evidence(c, p), fit_evidence(c, mean(p.place), mean(p.reference)), 1e-9);
}

TEST(ScanEvidence, IsAntisymmetric) {
  // What the scan says for one place it says against the other.
  const GlobalSearchConfig c;
  const Pair p = sixty_points(3);
  const double forward = evidence(c, p);
  const double back = scan_evidence(c, mean(p.reference), p.reference, mean(p.place), p.place);
  EXPECT_LT(forward, 0.0);
  EXPECT_NEAR(back, -forward, 1e-9);
  // With the points' ranges (their noise scale from the better fit) too.
  std::vector<float> ranges(60);
  for (size_t i = 0; i < 60; ++i) ranges[i] = 1.0f + 0.1f * static_cast<float>(i);
  const double scaled_forward =
      scan_evidence(c, mean(p.place), p.place, mean(p.reference), p.reference, ranges);
  const double scaled_back =
      scan_evidence(c, mean(p.reference), p.reference, mean(p.place), p.place, ranges);
  EXPECT_LT(scaled_forward, 0.0);
  EXPECT_NEAR(scaled_back, -scaled_forward, 1e-9);
}

TEST(ScanEvidence, WithoutMatchingResidualsItIsTheWholeScanStatistic) {
  const GlobalSearchConfig c;
  const Pair p = sixty_points(2);
  const double whole = fit_evidence(c, mean(p.place), mean(p.reference));
  // No residuals, different point counts.
  EXPECT_DOUBLE_EQ(scan_evidence(c, mean(p.place), {}, mean(p.reference), {}), whole);
  const std::vector<float> fewer(p.reference.begin(), p.reference.end() - 1);
  EXPECT_DOUBLE_EQ(scan_evidence(c, mean(p.place), p.place, mean(p.reference), fewer), whole);
}

}  // namespace
}  // namespace psoloc
