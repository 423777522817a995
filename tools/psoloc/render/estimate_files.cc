#include "tools/psoloc/render/estimate_files.h"

#include <algorithm>
#include <fstream>
#include <string>
#include <vector>

#include "core/io/csv_line.h"

namespace psoloc {

Result<std::vector<ReportRow>> read_report_rows(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) return make_error(path.string() + ": cannot open");
  std::string line;
  if (!std::getline(in, line)) return make_error(path.string() + ": empty");
  const std::vector<std::string> header = split_csv_line(line);
  const auto column = [&](const std::string& name) { return csv_column(header, name); };
  const int c_scan = column("scan");
  const int c_status = column("status");
  const int c_has = column("has_pose");
  const int c_x = column("x");
  const int c_y = column("y");
  const int c_theta = column("theta");
  const int c_hyp = column("hypotheses");
  const int c_sx = column("sigma_x");
  const int c_sy = column("sigma_y");
  const int c_st = column("sigma_theta");
  const int c_cxy = column("cov_xy");
  if (c_scan < 0 || c_status < 0 || c_has < 0 || c_x < 0 || c_y < 0 || c_theta < 0) {
    return make_error(path.string() +
                      ": header needs scan, status, has_pose, x, y and theta columns "
                      "(a `psoloc localize --report` CSV)");
  }
  const int needed = std::max({c_scan, c_status, c_has, c_x, c_y, c_theta});
  std::vector<ReportRow> rows;
  size_t number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    const std::vector<std::string> f = split_csv_line(line);
    const std::string where = path.string() + ":" + std::to_string(number);
    if (static_cast<int>(f.size()) <= needed) {
      return make_error(where + ": expected " + std::to_string(header.size()) + " fields, got " +
                        std::to_string(f.size()));
    }
    const auto cell = [&](int c) -> const std::string& { return f[static_cast<size_t>(c)]; };
    try {
      ReportRow row;
      row.scan = std::stoul(cell(c_scan));
      row.status = cell(c_status);
      row.has_pose = cell(c_has) == "1";
      row.pose = Pose2(std::stod(cell(c_x)), std::stod(cell(c_y)), std::stod(cell(c_theta)));
      if (c_hyp >= 0 && c_hyp < static_cast<int>(f.size()) && !cell(c_hyp).empty()) {
        row.hypotheses = std::stoi(cell(c_hyp));
      }
      if (c_sx >= 0 && c_sy >= 0 && c_st >= 0 &&
          std::max({c_sx, c_sy, c_st}) < static_cast<int>(f.size()) && !cell(c_sx).empty() &&
          !cell(c_sy).empty() && !cell(c_st).empty()) {
        row.sigma =
            Eigen::Vector3d(std::stod(cell(c_sx)), std::stod(cell(c_sy)), std::stod(cell(c_st)));
        if (c_cxy >= 0 && c_cxy < static_cast<int>(f.size()) && !cell(c_cxy).empty()) {
          row.cov_xy = std::stod(cell(c_cxy));
        }
      }
      rows.push_back(std::move(row));
    } catch (const std::exception&) {
      return make_error(where + ": not a number");
    }
  }
  return rows;
}

}  // namespace psoloc
