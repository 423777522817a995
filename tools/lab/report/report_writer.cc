#include "tools/lab/report/report_writer.h"

#include <algorithm>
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

void ReportWriter::losses_section(const std::string& heading_text) {
  heading(2, heading_text);
  if (losses_.empty()) {
    paragraph("No row of any table loses to the paper.");
    return;
  }
  std::vector<std::string> columns;
  for (const Loss& loss : losses_) {
    if (std::find(columns.begin(), columns.end(), loss.column) == columns.end()) {
      columns.push_back(loss.column);
    }
  }
  std::string text;
  for (const std::string& column : columns) {
    int count = 0;
    std::string items;
    std::string last_table;
    for (const Loss& loss : losses_) {
      if (loss.column != column) continue;
      ++count;
      if (loss.table != last_table) {
        items.append(last_table.empty() ? "" : "; ").append(loss.table).append(": ");
        last_table = loss.table;
      } else {
        items.append(", ");
      }
      // A row's key cells are joined with commas, so each row is bracketed.
      if (loss.row.empty()) {
        items.append(loss.what);
      } else {
        items.append("(").append(loss.row).append(")");
      }
    }
    text.append("- **").append(column).append("** does NOT beat the paper in ");
    text.append(std::to_string(count)).append(count == 1 ? " row: " : " rows: ");
    text.append(items).append(".\n");
  }
  paragraph(text);
}

void ReportWriter::table(const ReportTable& table) {
  for (size_t h = 0; h < table.headers.size(); ++h) {
    const std::string& header = table.headers[h];
    const size_t colon = header.find(':');
    if (colon == std::string::npos || header.find("vs paper", colon) == std::string::npos) continue;
    for (const std::vector<std::string>& row : table.rows) {
      if (h >= row.size() || row[h] != "does NOT beat the paper") continue;
      // Key cells: the leading columns before the first "paper ..." or preset column.
      std::string key;
      for (size_t i = 0; i < row.size() && i < table.headers.size(); ++i) {
        const std::string& name = table.headers[i];
        if (name.rfind("paper", 0) == 0 || name.find(':') != std::string::npos) break;
        key.append(key.empty() ? "" : ", ").append(name).append(" ").append(row[i]);
      }
      losses_.push_back({header.substr(0, colon), table.name, key, header.substr(colon + 2)});
    }
  }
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
