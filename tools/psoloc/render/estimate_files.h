#pragma once

// Reading the estimates of a run back for rendering, from its report CSV
// (`psoloc localize --report`).

#include <Eigen/Core>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/geometry/pose2.h"

namespace psoloc {

// One row of a run report CSV (`psoloc localize --report`).
struct ReportRow {
  size_t scan = 0;
  std::string status;  // LOCALIZED, UNVERIFIED, AMBIGUOUS, ...
  bool has_pose = false;
  Pose2 pose;
  int hypotheses = 0;                    // 0 when the report has no such column
  std::optional<Eigen::Vector3d> sigma;  // 1-sigma x (m), y (m), theta (rad), when present
  double cov_xy = 0.0;                   // m^2; 0 when the report has no cov_xy column
};

// Every row of a run report. Needs the columns scan, status, has_pose, x, y and
// theta; hypotheses, sigma_x/sigma_y/sigma_theta and cov_xy are read when present
// (an empty sigma cell = no covariance for that scan). Errors name the file and line.
Result<std::vector<ReportRow>> read_report_rows(const std::filesystem::path& path);

}  // namespace psoloc
