#include "core/localize/odometry_noise_scale.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/common/random.h"

namespace psoloc {
namespace {

TEST(OdometryNoiseScale, StartsFromTheModel) {
  OdometryNoiseScale scale;
  EXPECT_EQ(scale.scale(), 1.0);
  scale.add(5.0, 1.0, 0.0);  // no motion: tells nothing
  EXPECT_EQ(scale.scale(), 1.0);
}

TEST(OdometryNoiseScale, RecoversTheShareOfTheModelTheCorrectionsShow) {
  // Corrections c with E|c|^2 = a + k b, here |c|^2 = (a + k b) chi^2_1 draws.
  Rng rng(3);
  for (const double k : {0.0, 0.05, 0.5, 3.0}) {
    OdometryNoiseScale scale;
    for (int step = 0; step < 4000; ++step) {
      const double a = 1e-4 * rng.uniform(0.5, 1.5);
      const double b = 2e-3 * rng.uniform(0.5, 1.5);
      const double z = rng.normal(0.0, 1.0);
      scale.add((a + k * b) * z * z, a, b);
    }
    EXPECT_NEAR(scale.scale(), k, 0.05 + 0.1 * k) << "k = " << k;
  }
}

TEST(OdometryNoiseScale, IsNeverBelowZeroAndResets) {
  OdometryNoiseScale scale;
  for (int step = 0; step < 10; ++step) scale.add(0.0, 1.0, 1e-3);
  EXPECT_EQ(scale.scale(), 0.0);
  scale.reset();
  EXPECT_EQ(scale.scale(), 1.0);
}

}  // namespace
}  // namespace psoloc
