#pragma once

// Scoring one localization run for `psoloc-lab bench integrity` (issue 10): how many
// verified (LOCALIZED) poses, how many of them wrong, coverage, scans to the first
// fix, the AMBIGUOUS share, and the NEES of the verified poses' covariance and of
// the unverified estimates' (the hypothesis at the truth). Rows of
// the report sum these over seeds (or global starts).

#include <cstddef>
#include <optional>
#include <vector>

#include "core/eval/localization_metrics.h"
#include "core/geometry/pose2.h"
#include "core/localize/localizer.h"

namespace psoloc {

// What the scorer needs of one scan.
struct JudgedScan {
  LocalizationResult result;  // hypotheses, covariance, status, pose
  Pose2 truth;
  bool judged = true;  // false: no trustworthy truth here (real logs); not scored
};

struct RunScore {
  size_t scans = 0;
  size_t judged = 0;        // scans with a trustworthy truth
  size_t verified = 0;      // LOCALIZED on a judged scan
  size_t wrong = 0;         // of those, out of tolerance
  size_t ambiguous = 0;     // AMBIGUOUS scans (judged or not)
  size_t after_unique = 0;  // judged scans from the first unique observation on
  size_t verified_after_unique = 0;
  std::optional<size_t> scans_to_fix;  // scans fed up to and including the first LOCALIZED
  size_t after_fix = 0;                // judged scans from the first LOCALIZED one on
  size_t verified_after_fix = 0;
  double error_sum_m = 0.0;  // translation error over verified, correct poses
  double nees_sum = 0.0;     // over verified, correct poses with a covariance
  size_t nees_count = 0;
  double nees_sum_all = 0.0;  // over every verified pose with a covariance
  size_t nees_count_all = 0;
  // Over judged scans with a pose that is not verified: the estimate that is at the
  // truth (within the tolerance; the nearest), when there is one. A hypothesis the
  // robot may still be at says how sure it is too; one at a twin is not wrong, only
  // not the truth, so it is not scored.
  double unverified_nees_sum = 0.0;
  size_t unverified_nees_count = 0;
  double hypotheses_sum = 0.0;  // hypotheses reported, summed over scans
};

// The normalized estimation error squared of `estimate` against `truth`:
// e^T covariance^-1 e with e = (dx, dy, dtheta wrapped). 3 on average when the
// covariance is right for three degrees of freedom. NaN for a singular covariance.
double nees(const Pose2& estimate, const PoseCovariance& covariance, const Pose2& truth);

// The estimates an unverified scan offers: its hypotheses, or its pose when it
// lists none.
std::vector<PoseHypothesis> unverified_estimates(const LocalizationResult& result);

// Scores the scans in order; a verified pose outside `tolerance` is wrong
// (kSimulationTolerance, kReferenceTolerance). unique_from: the index of the first scan after which
// the data can tell the truth from every look-alike (nullopt: never, or unknown).
RunScore score_run(const std::vector<JudgedScan>& scans, std::optional<size_t> unique_from,
                   const PoseTolerance& tolerance);

// Sums of several runs (one report row); scans_to_fix is kept per run by the caller.
void accumulate(RunScore& total, const RunScore& run);

}  // namespace psoloc
