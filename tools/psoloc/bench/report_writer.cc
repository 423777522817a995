#include "tools/psoloc/bench/report_writer.h"

#include <cmath>
#include <cstdio>
#include <fstream>

namespace psoloc {

namespace {

Status write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  if (!out) return make_error(path.string() + ": cannot write");
  out << text;
  if (!out) return make_error(path.string() + ": write failed");
  return Status::Ok();
}

std::string markdown_cell(const std::string& text) {
  std::string cell;
  for (const char c : text) {
    if (c == '|') {
      cell += "\\|";
    } else if (c == '\n') {
      cell += ' ';
    } else {
      cell += c;
    }
  }
  return cell;
}

}  // namespace

ReportWriter::ReportWriter(std::filesystem::path out_dir) : out_dir_(std::move(out_dir)) {}

void ReportWriter::heading(int level, const std::string& text) {
  markdown_ += std::string(static_cast<size_t>(level), '#') + " " + text + "\n\n";
}

void ReportWriter::paragraph(const std::string& text) { markdown_ += text + "\n\n"; }

void ReportWriter::table(const ReportTable& table) {
  // Appends only: GCC 12 warns (-Wrestrict, a false positive) on "x" + str chains.
  const auto add_row = [](const std::vector<std::string>& cells, size_t columns, std::string& md,
                          std::string& csv) {
    md.append("|");
    for (size_t i = 0; i < columns; ++i) {
      const std::string cell = i < cells.size() ? cells[i] : std::string();
      md.append(" ").append(markdown_cell(cell)).append(" |");
      if (i > 0) csv.append(",");
      csv.append(csv_field(cell));
    }
    md.append("\n");
    csv.append("\n");
  };
  const size_t columns = table.headers.size();
  std::string md;
  std::string csv;
  add_row(table.headers, columns, md, csv);
  md.append("|");
  for (size_t i = 0; i < columns; ++i) md.append(" --- |");
  md.append("\n");
  for (const auto& row : table.rows) add_row(row, columns, md, csv);
  markdown_.append(md).append("\nCSV: [").append(table.name).append(".csv](");
  markdown_.append(table.name).append(".csv)\n\n");
  if (Status s = write_text(out_dir_ / (table.name + ".csv"), csv); !s.ok()) {
    errors_.push_back(s.error());
  }
}

void ReportWriter::figure(const std::string& file_name, const std::string& caption,
                          const std::string& svg) {
  markdown_ += "![" + caption + "](" + file_name + ")\n\n*" + caption + "*\n\n";
  if (Status s = write_text(out_dir_ / file_name, svg); !s.ok()) errors_.push_back(s.error());
}

Status ReportWriter::finish() {
  if (!errors_.empty()) return make_error(errors_.front());
  return write_text(out_dir_ / "report.md", markdown_);
}

std::string fixed(double value, int decimals) {
  if (!std::isfinite(value)) return "n/a";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (const char c : text) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return quoted + "\"";
}

std::string compare_to_paper(double measured, double paper, double tolerance) {
  if (!std::isfinite(measured) || !std::isfinite(paper)) return "no comparison";
  if (std::abs(measured - paper) <= tolerance) return "ties the paper";
  return measured < paper ? "beats the paper" : "does NOT beat the paper";
}

}  // namespace psoloc
