#include "tools/lab/integrity/integrity_score.h"

#include <Eigen/Cholesky>
#include <cmath>
#include <limits>

#include "core/geometry/angle.h"

namespace psoloc {

double nees(const Pose2& estimate, const PoseCovariance& covariance, const Pose2& truth) {
  const Eigen::Vector3d e(estimate.x - truth.x, estimate.y - truth.y,
                          angle_diff(estimate.theta, truth.theta));
  const Eigen::LDLT<Eigen::Matrix3d> ldlt(covariance);
  if (ldlt.info() != Eigen::Success || !(ldlt.vectorD().minCoeff() > 0.0)) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  return e.dot(ldlt.solve(e));
}

std::vector<PoseHypothesis> unverified_estimates(const LocalizationResult& result) {
  if (!result.hypotheses.empty()) return result.hypotheses;
  if (!result.has_pose || !result.covariance) return {};
  return {PoseHypothesis{result.pose, *result.covariance, 0.0, 1.0}};
}

namespace {

// unverified_estimates()' NEES of the one nearest the truth among those within the
// tolerance; NaN when none is.
double unverified_nees(const LocalizationResult& result, const Pose2& truth,
                       const PoseTolerance& tolerance) {
  double nearest_m = std::numeric_limits<double>::infinity();
  double value = std::numeric_limits<double>::quiet_NaN();
  for (const PoseHypothesis& h : unverified_estimates(result)) {
    const PoseError error = pose_error(h.pose, truth);
    if (!within_tolerance(error, tolerance) || !(error.translation_m() < nearest_m)) continue;
    nearest_m = error.translation_m();
    value = nees(h.pose, h.covariance, truth);
  }
  return value;
}

}  // namespace

RunScore score_run(const std::vector<JudgedScan>& scans, std::optional<size_t> unique_from,
                   const PoseTolerance& tolerance) {
  RunScore score;
  score.scans = scans.size();
  for (size_t i = 0; i < scans.size(); ++i) {
    const JudgedScan& s = scans[i];
    const LocalizationResult& r = s.result;
    score.hypotheses_sum += static_cast<double>(r.hypotheses.size());
    if (r.status == LocalizationStatus::kAmbiguous) ++score.ambiguous;
    const bool verified = r.status == LocalizationStatus::kLocalized && r.has_pose;
    if (verified && !score.scans_to_fix) score.scans_to_fix = i + 1;
    if (!s.judged) continue;
    ++score.judged;
    if (score.scans_to_fix) ++score.after_fix;
    const bool after_unique = unique_from.has_value() && i >= *unique_from;
    if (after_unique) ++score.after_unique;
    if (!verified) {
      const double value = unverified_nees(r, s.truth, tolerance);
      if (std::isfinite(value)) {
        score.unverified_nees_sum += value;
        ++score.unverified_nees_count;
      }
      continue;
    }
    ++score.verified;
    ++score.verified_after_fix;
    if (after_unique) ++score.verified_after_unique;
    const PoseError error = pose_error(r.pose, s.truth);
    const bool wrong = !within_tolerance(error, tolerance);
    if (wrong) ++score.wrong;
    if (!wrong) score.error_sum_m += error.translation_m();
    if (!r.covariance) continue;
    const double value = nees(r.pose, *r.covariance, s.truth);
    if (!std::isfinite(value)) continue;
    score.nees_sum_all += value;
    ++score.nees_count_all;
    if (!wrong) {
      score.nees_sum += value;
      ++score.nees_count;
    }
  }
  return score;
}

void accumulate(RunScore& total, const RunScore& run) {
  total.scans += run.scans;
  total.judged += run.judged;
  total.verified += run.verified;
  total.wrong += run.wrong;
  total.ambiguous += run.ambiguous;
  total.after_unique += run.after_unique;
  total.verified_after_unique += run.verified_after_unique;
  total.after_fix += run.after_fix;
  total.verified_after_fix += run.verified_after_fix;
  total.error_sum_m += run.error_sum_m;
  total.nees_sum += run.nees_sum;
  total.nees_count += run.nees_count;
  total.nees_sum_all += run.nees_sum_all;
  total.nees_count_all += run.nees_count_all;
  total.unverified_nees_sum += run.unverified_nees_sum;
  total.unverified_nees_count += run.unverified_nees_count;
  total.hypotheses_sum += run.hypotheses_sum;
}

}  // namespace psoloc
