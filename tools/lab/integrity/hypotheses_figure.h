#pragma once

// The integrity bench's figure of one run over time: how far each of the best
// hypotheses and the LOCALIZED pose are from the truth, a status band (one cell
// per scan: LOCALIZED, AMBIGUOUS, ...), and the number of hypotheses and the
// best one's share of the evidence, on one scan axis.

#include <string>
#include <vector>

#include "tools/lab/integrity/integrity_score.h"

namespace psoloc {

// How many hypotheses of the run are drawn, best first.
inline constexpr size_t kFigureHypotheses = 4;

std::string hypotheses_figure_svg(const std::string& title, const std::vector<JudgedScan>& scans);

}  // namespace psoloc
