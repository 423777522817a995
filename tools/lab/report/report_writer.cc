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

namespace {

std::string placeholder_text(const std::string& key) { return "<!-- psoloc:fill " + key + " -->"; }

void markdown_rows(const std::vector<std::string>& headers,
                   const std::vector<std::vector<std::string>>& rows,
                   const std::vector<size_t>& columns, std::string& md) {
  const auto add = [&](const std::vector<std::string>& cells) {
    md.append("|");
    for (const size_t i : columns) {
      md.append(" ")
          .append(markdown_cell(i < cells.size() ? cells[i] : std::string()))
          .append(" |");
    }
    md.append("\n");
  };
  add(headers);
  md.append("|");
  for (size_t i = 0; i < columns.size(); ++i) md.append(" --- |");
  md.append("\n");
  for (const auto& row : rows) add(row);
}

}  // namespace

std::string ReportWriter::table_markdown(const ReportTable& table) {
  // Appends only: GCC 12 warns (-Wrestrict, a false positive) on "x" + str chains.
  const size_t columns = table.headers.size();
  std::string csv;
  const auto add_csv = [&](const std::vector<std::string>& cells) {
    for (size_t i = 0; i < columns; ++i) {
      if (i > 0) csv.append(",");
      csv.append(csv_field(i < cells.size() ? cells[i] : std::string()));
    }
    csv.append("\n");
  };
  add_csv(table.headers);
  for (const auto& row : table.rows) add_csv(row);
  if (Status s = write_text(out_dir_ / (table.name + ".csv"), csv); !s.ok()) {
    errors_.push_back(s.error());
  }

  std::string md;
  // Without column groups there is nothing to split by: the table is shown whole.
  const bool grouped_columns =
      std::any_of(table.headers.begin(), table.headers.end(),
                  [](const std::string& h) { return h.find(": ") != std::string::npos; });
  if (columns <= kMaxMarkdownColumns || !grouped_columns) {
    std::vector<size_t> all(columns);
    for (size_t i = 0; i < columns; ++i) all[i] = i;
    markdown_rows(table.headers, table.rows, all, md);
  } else {
    std::vector<size_t> keys;
    std::vector<size_t> shared;
    std::vector<std::string> groups;
    std::map<std::string, std::vector<size_t>> grouped;
    bool in_keys = true;
    for (size_t i = 0; i < columns; ++i) {
      const std::string& h = table.headers[i];
      const size_t colon = h.find(": ");
      if (colon == std::string::npos) {
        if (h.rfind("paper", 0) == 0) in_keys = false;
        (in_keys ? keys : shared).push_back(i);
        continue;
      }
      in_keys = false;
      const std::string group = h.substr(0, colon);
      if (grouped.find(group) == grouped.end()) groups.push_back(group);
      grouped[group].push_back(i);
    }
    std::vector<std::string> headers = table.headers;
    for (auto& h : headers) {
      if (const size_t colon = h.find(": "); colon != std::string::npos) h = h.substr(colon + 2);
    }
    if (!shared.empty()) {
      std::vector<size_t> cols = keys;
      cols.insert(cols.end(), shared.begin(), shared.end());
      md.append("**The paper and the shared columns**\n\n");
      markdown_rows(headers, table.rows, cols, md);
      md.append("\n");
    }
    for (const std::string& group : groups) {
      std::vector<size_t> cols = keys;
      cols.insert(cols.end(), grouped[group].begin(), grouped[group].end());
      md.append("**").append(group).append("**\n\n");
      markdown_rows(headers, table.rows, cols, md);
      md.append("\n");
    }
  }
  md.append("\nCSV (all columns): [").append(table.name).append(".csv](");
  md.append(table.name).append(".csv)\n\n");
  return md;
}

void ReportWriter::table(const ReportTable& table) { markdown_.append(table_markdown(table)); }

void ReportWriter::placeholder(const std::string& key) {
  markdown_ += placeholder_text(key) + "\n\n";
}

void ReportWriter::fill(const std::string& key, const std::string& markdown) {
  fills_[key] = markdown;
}

void ReportWriter::figure(const std::string& file_name, const std::string& caption,
                          const std::string& svg) {
  markdown_ += "![" + caption + "](" + file_name + ")\n\n*" + caption + "*\n\n";
  if (Status s = write_text(out_dir_ / file_name, svg); !s.ok()) errors_.push_back(s.error());
}

Status ReportWriter::finish() {
  if (!errors_.empty()) return make_error(errors_.front());
  std::string text = markdown_;
  for (size_t at = text.find("<!-- psoloc:fill "); at != std::string::npos;
       at = text.find("<!-- psoloc:fill ", at)) {
    const size_t end = text.find(" -->", at);
    const std::string key = text.substr(at + 17, end - at - 17);
    const auto it = fills_.find(key);
    if (it == fills_.end())
      return make_error("report.md: the placeholder '" + key + "' was never filled");
    text.replace(at, end + 4 - at, it->second);
    at += it->second.size();
  }
  return write_text(out_dir_ / "report.md", text);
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

}  // namespace psoloc
