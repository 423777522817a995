#include "core/io/hypotheses_csv.h"

#include <algorithm>
#include <array>
#include <fstream>
#include <sstream>
#include <string>

#include "core/io/csv_line.h"

namespace psoloc {

namespace {

// The covariance's upper triangle in the header's order.
constexpr std::array<std::array<int, 2>, 6> kCovarianceCells = {
    {{0, 0}, {0, 1}, {0, 2}, {1, 1}, {1, 2}, {2, 2}}};
constexpr std::array<const char*, 6> kCovarianceColumns = {"cov_xx", "cov_xy", "cov_xt",
                                                           "cov_yy", "cov_yt", "cov_tt"};

}  // namespace

std::filesystem::path hypotheses_csv_path(const std::filesystem::path& report_path) {
  std::filesystem::path path = report_path;
  path.replace_extension(".hypotheses.csv");
  return path;
}

void write_hypotheses_header(std::FILE* out) { std::fprintf(out, "%s\n", kHypothesesCsvHeader); }

void write_hypotheses_rows(std::FILE* out, size_t scan,
                           const std::vector<PoseHypothesis>& hypotheses) {
  for (size_t k = 0; k < hypotheses.size(); ++k) {
    const PoseHypothesis& h = hypotheses[k];
    std::fprintf(out, "%zu,%zu,%.6f,%.6f,%.6f,%.6f,%.6g", scan, k + 1, h.pose.x, h.pose.y,
                 h.pose.theta, h.share, h.evidence);
    const bool has_covariance = !h.covariance.isZero(0.0);
    for (const auto& [i, j] : kCovarianceCells) {
      if (has_covariance) {
        std::fprintf(out, ",%.9g", h.covariance(i, j));
      } else {
        std::fprintf(out, ",");
      }
    }
    std::fprintf(out, "\n");
  }
}

Result<std::vector<HypothesisRow>> read_hypotheses_csv(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) return make_error(path.string() + ": cannot open");
  std::string line;
  if (!std::getline(in, line)) return make_error(path.string() + ": empty");
  const std::vector<std::string> header = split_csv_line(line);
  const auto column = [&](const std::string& name) { return csv_column(header, name); };
  const int c_scan = column("scan");
  const int c_rank = column("rank");
  const int c_x = column("x");
  const int c_y = column("y");
  const int c_theta = column("theta");
  const int c_share = column("share");
  const int c_evidence = column("evidence");
  std::array<int, 6> c_cov{};
  bool with_covariance = true;
  for (size_t k = 0; k < c_cov.size(); ++k) {
    c_cov[k] = column(kCovarianceColumns[k]);
    with_covariance = with_covariance && c_cov[k] >= 0;
  }
  if (c_scan < 0 || c_rank < 0 || c_x < 0 || c_y < 0 || c_theta < 0 || c_share < 0) {
    return make_error(path.string() +
                      ": header needs scan, rank, x, y, theta and share columns (a "
                      "`psoloc localize --report` hypotheses CSV: " +
                      kHypothesesCsvHeader + ")");
  }
  std::vector<HypothesisRow> rows;
  size_t number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    const std::vector<std::string> f = split_csv_line(line);
    const std::string where = path.string() + ":" + std::to_string(number);
    if (f.size() != header.size()) {
      return make_error(where + ": expected " + std::to_string(header.size()) + " fields, got " +
                        std::to_string(f.size()));
    }
    const auto cell = [&](int c) -> const std::string& { return f[static_cast<size_t>(c)]; };
    try {
      HypothesisRow row;
      row.scan = std::stoul(cell(c_scan));
      row.rank = std::stoul(cell(c_rank));
      row.pose = Pose2(std::stod(cell(c_x)), std::stod(cell(c_y)), std::stod(cell(c_theta)));
      row.share = std::stod(cell(c_share));
      if (c_evidence >= 0 && !cell(c_evidence).empty()) row.evidence = std::stod(cell(c_evidence));
      if (with_covariance &&
          std::none_of(c_cov.begin(), c_cov.end(), [&](int c) { return cell(c).empty(); })) {
        PoseCovariance cov;
        for (size_t k = 0; k < c_cov.size(); ++k) {
          const auto [i, j] = kCovarianceCells[k];
          cov(i, j) = cov(j, i) = std::stod(cell(c_cov[k]));
        }
        row.covariance = cov;
      }
      rows.push_back(row);
    } catch (const std::exception&) {
      return make_error(where + ": not a number");
    }
  }
  return rows;
}

}  // namespace psoloc
