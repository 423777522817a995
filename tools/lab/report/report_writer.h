#pragma once

// ReportWriter: the bench's Markdown report with its CSV tables and SVG figures.
// Every table goes to report.md and, with the same cells, to <name>.csv, so the
// CSV and the report can never disagree.

#include <filesystem>
#include <string>
#include <vector>

#include "core/common/result.h"

namespace psoloc {

struct ReportTable {
  std::string name;  // CSV file stem, e.g. "table2_population"
  std::vector<std::string> headers;
  std::vector<std::vector<std::string>> rows;
};

class ReportWriter {
 public:
  explicit ReportWriter(std::filesystem::path out_dir);

  void heading(int level, const std::string& text);
  void paragraph(const std::string& text);
  // Markdown table in the report and DIR/<name>.csv.
  void table(const ReportTable& table);
  // A section listing every "does NOT beat the paper" cell of the tables so far,
  // per column prefix ("default_preset", ...) and table: the losses in one place,
  // read from the tables themselves.
  void losses_section(const std::string& heading_text);
  // Writes DIR/<file_name> and links it from the report.
  void figure(const std::string& file_name, const std::string& caption, const std::string& svg);

  // Writes report.md (and every pending file). Errors name the file.
  Status finish();
  const std::filesystem::path& out_dir() const { return out_dir_; }

 private:
  std::filesystem::path out_dir_;
  std::string markdown_;
  std::vector<std::string> errors_;
  struct Loss {
    std::string column;  // header prefix before ':', e.g. "default_preset"
    std::string table;
    std::string row;   // the row's key cells, e.g. "pcL % 10, pcc % 10"
    std::string what;  // the verdict column, e.g. "vs paper (LM %)"
  };
  std::vector<Loss> losses_;
};

// Fixed-point text for a measured number, e.g. fixed(2.256, 2) == "2.26"; "nan"
// stays visible as "n/a".
std::string fixed(double value, int decimals);

// One CSV field, quoted when it holds a comma, quote or newline.
std::string csv_field(const std::string& text);

// Lower-is-better comparison of psoloc's number with the paper's, in words:
// "beats the paper", "ties the paper" (within tolerance) or "does NOT beat the paper".
std::string compare_to_paper(double measured, double paper, double tolerance = 1e-9);

}  // namespace psoloc
