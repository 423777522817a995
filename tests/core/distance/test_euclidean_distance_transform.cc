#include "core/distance/euclidean_distance_transform.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/common/random.h"

namespace psoloc {
namespace {

TEST(LowerEnvelope1d, MatchesBruteForce) {
  Rng rng(1);
  std::vector<double> sites;
  std::vector<double> costs;
  double x = -5.0;
  for (int i = 0; i < 60; ++i) {
    x += rng.uniform(0.01, 0.5);
    sites.push_back(x);
    costs.push_back(rng.bernoulli(0.3) ? std::numeric_limits<double>::infinity()
                                       : rng.uniform(0.0, 4.0));
  }
  std::vector<double> queries;
  for (double q = -8.0; q < 25.0; q += 0.037) queries.push_back(q);
  std::vector<double> out(queries.size());
  lower_envelope_1d(sites, costs, queries, out);
  for (size_t q = 0; q < queries.size(); ++q) {
    double best = std::numeric_limits<double>::infinity();
    for (size_t s = 0; s < sites.size(); ++s) {
      best = std::min(best, (queries[q] - sites[s]) * (queries[q] - sites[s]) + costs[s]);
    }
    EXPECT_NEAR(out[q], best, 1e-9 * (1.0 + best)) << queries[q];
  }
}

TEST(LowerEnvelope1d, NoFiniteSiteIsInfinite) {
  const std::vector<double> sites = {0.0, 1.0};
  const std::vector<double> costs(2, std::numeric_limits<double>::infinity());
  const std::vector<double> queries = {0.5};
  std::vector<double> out(1);
  lower_envelope_1d(sites, costs, queries, out);
  EXPECT_TRUE(std::isinf(out[0]));
}

TEST(EuclideanDistanceTransform, SameLatticeMatchesBruteForce) {
  constexpr int kW = 37;
  constexpr int kH = 23;
  Rng rng(2);
  std::vector<uint8_t> occupied(kW * kH, 0);
  for (auto& v : occupied) v = rng.bernoulli(0.03) ? 1 : 0;
  occupied[5] = 1;
  const std::vector<float> d = euclidean_distance_transform(occupied, kW, kH);
  for (int j = 0; j < kH; ++j) {
    for (int i = 0; i < kW; ++i) {
      double best = std::numeric_limits<double>::infinity();
      for (int sj = 0; sj < kH; ++sj) {
        for (int si = 0; si < kW; ++si) {
          if (occupied[sj * kW + si]) best = std::min(best, std::hypot(si - i, sj - j));
        }
      }
      EXPECT_NEAR(d[j * kW + i], best, 1e-5) << i << "," << j;
    }
  }
}

TEST(EuclideanDistanceTransform, OffLatticeQueriesAreExact) {
  // Sites at cell centres of a 0.05 m grid; queries on a shifted 0.02 m lattice.
  constexpr int kW = 20;
  constexpr int kH = 15;
  Rng rng(3);
  std::vector<uint8_t> occupied(kW * kH, 0);
  for (auto& v : occupied) v = rng.bernoulli(0.05) ? 1 : 0;
  const Lattice1d sx{0.025, 0.05, kW};
  const Lattice1d sy{0.025, 0.05, kH};
  const Lattice1d qx{-0.3, 0.02, 80};
  const Lattice1d qy{-0.21, 0.02, 60};
  std::vector<float> out(80 * 60);
  euclidean_distance_transform(occupied, sx, sy, qx, qy, out);
  for (int j = 0; j < qy.count; ++j) {
    for (int i = 0; i < qx.count; ++i) {
      const double x = qx.origin + i * qx.step;
      const double y = qy.origin + j * qy.step;
      double best = std::numeric_limits<double>::infinity();
      for (int sj = 0; sj < kH; ++sj) {
        for (int si = 0; si < kW; ++si) {
          if (occupied[sj * kW + si]) {
            best = std::min(best,
                            std::hypot(sx.origin + si * sx.step - x, sy.origin + sj * sy.step - y));
          }
        }
      }
      EXPECT_NEAR(out[j * qx.count + i], best, 1e-6);
    }
  }
}

}  // namespace
}  // namespace psoloc
