#pragma once

// ReportWriter: the bench's Markdown report with its CSV tables and SVG figures.
// Every table goes to report.md and, with the same cells, to <name>.csv, so the
// CSV and the report can never disagree. A table wider than kMaxMarkdownColumns is
// shown in the report as narrower tables over the same cells (one per column
// group, see table()); its CSV keeps every column in one file.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "core/common/result.h"

namespace psoloc {

// A reader takes in about this many columns at a glance.
inline constexpr size_t kMaxMarkdownColumns = 10;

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
  // Markdown table(s) in the report and DIR/<name>.csv. Headers "group: column"
  // form column groups (one per preset). When the table is wider than
  // kMaxMarkdownColumns, the report shows the ungrouped columns as one table
  // (skipped when they are only the key columns) and then one table per group,
  // each led by the key columns (the ungrouped columns before the first one whose
  // name starts with "paper").
  void table(const ReportTable& table);
  // Writes DIR/<file_name> and links it from the report.
  void figure(const std::string& file_name, const std::string& caption, const std::string& svg);
  // A place in the report filled later (a summary known only at the end).
  void placeholder(const std::string& key);
  void fill(const std::string& key, const std::string& markdown);
  // The Markdown of `table` as table() would write it, with its CSV written too.
  std::string table_markdown(const ReportTable& table);

  // Writes report.md (and every pending file). Errors name the file; an unfilled
  // placeholder is an error.
  Status finish();
  const std::filesystem::path& out_dir() const { return out_dir_; }
  const std::string& markdown() const { return markdown_; }

 private:
  std::filesystem::path out_dir_;
  std::string markdown_;
  std::vector<std::string> errors_;
  std::map<std::string, std::string> fills_;
};

// Fixed-point text for a measured number, e.g. fixed(2.256, 2) == "2.26"; "nan"
// stays visible as "n/a".
std::string fixed(double value, int decimals);

// One CSV field, quoted when it holds a comma, quote or newline.
std::string csv_field(const std::string& text);

}  // namespace psoloc
