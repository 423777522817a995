#pragma once

// The hypotheses companion of a run report (`psoloc localize --report R.csv` also
// writes R.hypotheses.csv): one row per scan and hypothesis, best first, with the
// pose, its share of the evidence and, where the localizer has one, its
// covariance. One definition of the columns, for the writer and for the readers
// (`psoloc render --report`).

#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <vector>

#include "core/common/result.h"
#include "core/localize/localizer.h"

namespace psoloc {

// scan, rank (1 = best), x, y (m), theta (rad), share [0, 1], evidence, and the
// covariance's upper triangle cov_xx, cov_xy, cov_xt, cov_yy, cov_yt, cov_tt
// (m^2, m*rad, rad^2; empty when the hypothesis carries none).
inline constexpr const char* kHypothesesCsvHeader =
    "scan,rank,x,y,theta,share,evidence,cov_xx,cov_xy,cov_xt,cov_yy,cov_yt,cov_tt";

struct HypothesisRow {
  size_t scan = 0;
  size_t rank = 1;  // 1 = the best
  Pose2 pose;
  double share = 0.0;
  double evidence = 0.0;
  std::optional<PoseCovariance> covariance;
};

// "run.csv" -> "run.hypotheses.csv" (same folder; any extension is replaced).
std::filesystem::path hypotheses_csv_path(const std::filesystem::path& report_path);

// The header line (with its newline), then write_hypotheses_rows per scan.
void write_hypotheses_header(std::FILE* out);
// One row per hypothesis of `hypotheses` (best first), for scan `scan`. A zero
// covariance matrix is written as empty cells (the localizer keeps none).
void write_hypotheses_rows(std::FILE* out, size_t scan,
                           const std::vector<PoseHypothesis>& hypotheses);

// Every row of the file. The header must name at least scan, rank, x, y, theta and
// share; evidence and the covariance cells are read when present. Errors name the
// file and line.
Result<std::vector<HypothesisRow>> read_hypotheses_csv(const std::filesystem::path& path);

}  // namespace psoloc
