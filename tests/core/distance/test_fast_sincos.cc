#include "core/distance/fast_sincos.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/common/random.h"

namespace psoloc {
namespace {

void expect_close(double angle) {
  const SinCos sc = fast_sincos(angle);
  EXPECT_NEAR(sc.sin, std::sin(angle), 2e-9) << "angle " << angle;
  EXPECT_NEAR(sc.cos, std::cos(angle), 2e-9) << "angle " << angle;
}

TEST(FastSinCos, MatchesLibmToFloatPrecision) {
  Rng rng(1);
  for (int i = 0; i < 20000; ++i) expect_close(rng.uniform(-4.0, 4.0));
  for (int i = 0; i < 2000; ++i) expect_close(rng.uniform(-1e6, 1e6));
  // Quadrant boundaries, where the rounding of the quadrant changes.
  for (int k = -8; k <= 8; ++k) {
    const double edge = (k + 0.5) * M_PI / 2.0;
    expect_close(edge);
    expect_close(std::nextafter(edge, 1e9));
    expect_close(std::nextafter(edge, -1e9));
  }
  expect_close(0.0);
  expect_close(-0.0);
  expect_close(999999.9);
  expect_close(1e6);  // the libm fallback from here on
  expect_close(-3e7);
}

TEST(FastSinCos, NonFiniteAnglesGiveNan) {
  for (double angle :
       {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
        -std::numeric_limits<double>::infinity()}) {
    const SinCos sc = fast_sincos(angle);
    EXPECT_TRUE(std::isnan(sc.sin));
    EXPECT_TRUE(std::isnan(sc.cos));
  }
}

}  // namespace
}  // namespace psoloc
