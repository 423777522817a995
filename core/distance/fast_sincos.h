#pragma once

// sin and cos of one angle for the fitness hot loop, accurate to float precision
// (|error| < 2e-9 for |angle| < 1e6 rad; the results feed float arithmetic).
// libm's double sincos was 141 instructions per fitness evaluation, ~6 % of a PSO
// run (callgrind, docs/results/microbench.md); this is ~40, branch-free and
// deterministic: plain double arithmetic, no table, no libm.

#include <bit>
#include <cmath>
#include <cstdint>

namespace psoloc {

struct SinCos {
  double sin = 0.0;
  double cos = 1.0;
};

inline SinCos fast_sincos(double angle_rad) {
  // Beyond this q * kPiOver2Hi is no longer exact; NaN and inf also go to libm.
  if (!(std::abs(angle_rad) < 1e6)) return {std::sin(angle_rad), std::cos(angle_rad)};
  // Cody-Waite reduction (fdlibm's split of pi/2; |q| < 2^20, so q * hi is exact) to
  // r in [-pi/4, pi/4] and the quadrant q, rounded to nearest by the 1.5 * 2^52
  // shift (no libm call, no int conversion; q mod 4 is in the low mantissa bits).
  constexpr double kTwoOverPi = 0.63661977236758134308;
  constexpr double kPiOver2Hi = 1.57079632673412561417;  // 33 bits of pi/2
  constexpr double kPiOver2Lo = 6.07710050650619224932e-11;
  constexpr double kShift = 0x1.8p52;
  const double shifted = angle_rad * kTwoOverPi + kShift;
  const double q = shifted - kShift;
  const uint64_t quadrant = std::bit_cast<uint64_t>(shifted);
  const double r = (angle_rad - q * kPiOver2Hi) - q * kPiOver2Lo;
  // Taylor series to r^9 and r^10 (truncation < 2e-9 on |r| <= pi/4), evaluated
  // in Estrin's scheme: a shorter dependency chain than Horner's, which sat
  // before every fitness evaluation's loop.
  const double z = r * r;
  const double z2 = z * z;
  const double s =
      r * ((1.0 + z * (-1.0 / 6)) + z2 * ((1.0 / 120 + z * (-1.0 / 5040)) + z2 * (1.0 / 362880)));
  const double c = (1.0 + z * -0.5) +
                   z2 * ((1.0 / 24 + z * (-1.0 / 720)) + z2 * (1.0 / 40320 + z * (-1.0 / 3628800)));
  // Quadrants 0..3: (s, c), (c, -s), (-s, -c), (-c, s); without branches, as the
  // quadrant of a swarm's headings is random.
  const uint64_t swap = uint64_t{0} - (quadrant & 1);
  const uint64_t s_bits = std::bit_cast<uint64_t>(s);
  const uint64_t c_bits = std::bit_cast<uint64_t>(c);
  const uint64_t sin_bits = ((c_bits & swap) | (s_bits & ~swap)) ^ ((quadrant & 2) << 62);
  const uint64_t cos_bits = ((s_bits & swap) | (c_bits & ~swap)) ^ (((quadrant + 1) & 2) << 62);
  return {std::bit_cast<double>(sin_bits), std::bit_cast<double>(cos_bits)};
}

}  // namespace psoloc
