#pragma once

// Reproduction verdicts in words, derived from the numbers by code: a psoloc
// number "reproduced" the paper's when it is within a stated tolerance of it;
// otherwise "differs because ..." when the data name a cause, else "not
// reproduced". Every verdict carries both numbers and the tolerance, so a reader
// (and a test) can check it against its row.

#include <string>

namespace psoloc {

// Within this share of the paper's value counts as reproduced (the paper's own
// seed-to-seed and table-to-table scatter is of this order: Table 2's Q_eP1 spans
// 1.69-2.43 at NP 70/50 with Ni >= 60).
inline constexpr double kReproducedRelative = 0.25;

// max(kReproducedRelative * |paper|, floor): the floor keeps a paper value of 0
// (Table 5's 0 % local minima) from demanding an exact 0.
double reproduction_tolerance(double paper, double floor);

// "reproduced (2.31 vs 2.25, within +-0.56)"; "not reproduced: higher (16.05 vs
// 2.25, tolerance +-0.56)"; with a non-empty cause and outside the tolerance:
// "differs because <cause> (0.79 vs 2.25, tolerance +-0.56)". "no comparison" when
// either number is not finite. `decimals` formats the numbers.
std::string reproduction_verdict(double measured, double paper, double tolerance, int decimals,
                                 const std::string& cause = "");

}  // namespace psoloc
