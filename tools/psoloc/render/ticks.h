#pragma once

// Axis ticks a reader can read: round values (1, 2 or 5 times a power of ten) on
// linear axes, and powers of ten (with 2 and 5 between them when the axis spans
// few decades) on log axes.

#include <string>
#include <vector>

namespace psoloc {

// The round step (1, 2 or 5 x 10^k) that cuts [lo, hi] into about `target` parts.
double nice_step(double lo, double hi, int target = 6);

// Multiples of nice_step(lo, hi, target) inside [lo, hi] (ends included within
// rounding). At least two ticks for any finite lo < hi.
std::vector<double> nice_ticks(double lo, double hi, int target = 6);

// Round ticks for a log10 axis over [lo, hi] (lo > 0): every power of ten inside,
// plus 2 x and 5 x when fewer than three decades are spanned; the two nearest
// round values when not even one power of ten is inside.
std::vector<double> log_ticks(double lo, double hi);

// A tick value as text with no more decimals than `step` needs: "0", "0.5", "1.25",
// "1e-03" for very small log ticks.
std::string tick_label(double value, double step);

}  // namespace psoloc
