#pragma once

// sin and cos of one angle for the fitness hot loop, accurate to float precision
// (|error| < 2e-9 for |angle| < 1e6 rad; the results feed float arithmetic).
// libm's double sincos was 141 instructions per fitness evaluation, ~6 % of a PSO
// run (callgrind, docs/results/microbench.md); this is ~35 and deterministic: plain
// double arithmetic, no table, no libm.

#include <cmath>

namespace psoloc {

struct SinCos {
  double sin = 0.0;
  double cos = 1.0;
};

inline SinCos fast_sincos(double angle_rad) {
  // Beyond this q * kPiOver2Hi is no longer exact; NaN and inf also go to libm.
  if (!(std::abs(angle_rad) < 1e6)) return {std::sin(angle_rad), std::cos(angle_rad)};
  // Cody-Waite reduction (fdlibm's split of pi/2; q < 2^20, so q * hi is exact) to
  // r in [-pi/4, pi/4] and the quadrant q.
  constexpr double kTwoOverPi = 0.63661977236758134308;
  constexpr double kPiOver2Hi = 1.57079632673412561417;  // 33 bits of pi/2
  constexpr double kPiOver2Lo = 6.07710050650619224932e-11;
  // Rounding by truncation of x +- 0.5: nearbyint is a libm call without SSE4.1.
  const double x = angle_rad * kTwoOverPi;
  const int quadrant = static_cast<int>(x + (x >= 0.0 ? 0.5 : -0.5));
  const double q = quadrant;
  const double r = (angle_rad - q * kPiOver2Hi) - q * kPiOver2Lo;
  const double r2 = r * r;
  // Taylor series to r^9 and r^10: truncation < 2e-9 on |r| <= pi/4.
  const double s =
      r * (1.0 + r2 * (-1.0 / 6 + r2 * (1.0 / 120 + r2 * (-1.0 / 5040 + r2 * (1.0 / 362880)))));
  const double c =
      1.0 + r2 * (-0.5 +
                  r2 * (1.0 / 24 + r2 * (-1.0 / 720 + r2 * (1.0 / 40320 + r2 * (-1.0 / 3628800)))));
  switch (quadrant & 3) {
    case 0:
      return {s, c};
    case 1:
      return {c, -s};
    case 2:
      return {-s, -c};
    default:
      return {-c, s};
  }
}

}  // namespace psoloc
