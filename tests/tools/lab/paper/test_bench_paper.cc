// The quick paper bench, in process: every section is present, the summary table
// is at the top, every verdict agrees with the numbers it carries, no Markdown
// table is wider than ten columns, every figure has axis titles, a legend and no
// overlapping text, every table's CSV parses with finite numbers, and the same
// seed gives the same numbers.

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/figure_check.h"
#include "tools/lab/paper/paper_bench.h"
#include "tools/lab/paper/paper_reference.h"
#include "tools/lab/report/report_writer.h"
#include "tools/lab/report/verdict.h"
#include "tools/psoloc/render/text_box.h"
#include "tools/psoloc/run/progress.h"

namespace psoloc {
namespace {

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

// Splits one CSV line, honouring double quotes.
std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        fields.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        fields.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  return fields;
}

std::vector<std::vector<std::string>> read_csv(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) rows.push_back(split_csv(line));
  return rows;
}

// A cell that starts like a number must be a whole finite number.
bool numeric_cell_is_finite(const std::string& cell) {
  if (cell.empty() || !(std::isdigit(static_cast<unsigned char>(cell[0])) || cell[0] == '-')) {
    return true;
  }
  if (cell == "-") return true;
  // "a-b" ranges and "n/N" counts: check each part.
  for (const char sep : {'/', '-'}) {
    const size_t at = cell.find(sep, 1);
    if (at != std::string::npos && cell.find(' ') == std::string::npos) {
      return numeric_cell_is_finite(cell.substr(0, at)) &&
             numeric_cell_is_finite(cell.substr(at + 1));
    }
  }
  if (cell.find(' ') != std::string::npos) return true;  // text such as "0.5 / 1"
  char* end = nullptr;
  const double v = std::strtod(cell.c_str(), &end);
  return end != nullptr && *end == '\0' && std::isfinite(v);
}

size_t count_cells(const std::string& markdown_row) {
  size_t n = 0;
  for (size_t i = 1; i < markdown_row.size(); ++i) {
    if (markdown_row[i] == '|' && markdown_row[i - 1] != '\\') ++n;
  }
  return n;
}

class QuickPaperBench : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    report_dir = new std::filesystem::path(std::filesystem::temp_directory_path() /
                                           ("psoloc-bench-test-" + std::to_string(::getpid())));
    PaperBenchOptions options;
    options.quick = true;
    options.seeds = 1;
    options.seed = 7;
    options.out_dir = *report_dir;
    options.progress = nullptr;
    report_summary = new Result<PaperBenchSummary>(run_paper_bench(options));
  }
  static void TearDownTestSuite() {
    std::error_code ec;
    std::filesystem::remove_all(*report_dir, ec);
    delete report_summary;
    delete report_dir;
  }
  static std::filesystem::path* report_dir;
  static Result<PaperBenchSummary>* report_summary;
};

std::filesystem::path* QuickPaperBench::report_dir = nullptr;
Result<PaperBenchSummary>* QuickPaperBench::report_summary = nullptr;

TEST_F(QuickPaperBench, WritesEverySection) {
  ASSERT_TRUE(report_summary->ok()) << report_summary->error();
  const std::string report = read_file(*report_dir / "report.md");
  for (const char* section :
       {"## Summary", "## 0. Accuracy with an exact map", "## 1. Simulation grid",
        "## 2. Population and iterations", "## 3. Field of view", "## 4. Odometry vs. PSO-ALM",
        "## 5. Optimizers with and without ALM", "## 6. Obstacles", "## 7. Convergence",
        "## Machine"}) {
    EXPECT_NE(report.find(section), std::string::npos) << section;
  }
  EXPECT_EQ(report.find("**ERROR**"), std::string::npos);
  EXPECT_EQ(report.find("beat the paper"), std::string::npos);  // a reproduction, not a contest
  EXPECT_EQ(report.find("psoloc:fill"), std::string::npos);
}

TEST_F(QuickPaperBench, QuickRunSaysItIsIndicative) {
  ASSERT_TRUE(report_summary->ok()) << report_summary->error();
  const std::string report = read_file(*report_dir / "report.md");
  const size_t banner = report.find("INDICATIVE ONLY");
  ASSERT_NE(banner, std::string::npos);
  EXPECT_LT(banner, report.find("## Summary"));
  EXPECT_NE(report.find("1 seeds per row"), std::string::npos);
  EXPECT_TRUE(report_summary->value().quick);
  EXPECT_EQ(report_summary->value().seeds, 1);
}

TEST_F(QuickPaperBench, SummaryTableComesFirstWithOneRowPerPaperResult) {
  ASSERT_TRUE(report_summary->ok()) << report_summary->error();
  const std::string report = read_file(*report_dir / "report.md");
  const size_t summary = report.find("## Summary");
  const size_t first_table = report.find("\n| ");
  ASSERT_NE(summary, std::string::npos);
  EXPECT_GT(first_table, summary);
  EXPECT_LT(first_table, report.find("## 0."));
  const auto rows = read_csv(*report_dir / "summary.csv");
  ASSERT_GE(rows.size(), 2u);
  EXPECT_EQ(rows[0][0], "paper result");
  EXPECT_EQ(rows[0].size(), 6u);  // result, paper, and value + verdict per preset
  std::string results;
  for (size_t r = 1; r < rows.size(); ++r) results += rows[r][0] + "\n";
  for (const char* result : {"Table 2:", "Table 3:", "Table 4:", "Table 5: PSO local minima",
                             "Table 5: PSO-ALM", "pcL 5 % / pcc 5 %", "pcL 10 % / pcc 10 %",
                             "handheld map", "RANSAC map", "Fig. 12", "Obstacles"}) {
    EXPECT_NE(results.find(result), std::string::npos) << result << " in\n" << results;
  }
  for (size_t r = 1; r < rows.size(); ++r) {
    for (size_t c : {3u, 5u}) {
      const std::string& v = rows[r][c];
      EXPECT_TRUE(v.rfind("reproduced", 0) == 0 || v.rfind("not reproduced", 0) == 0 ||
                  v.rfind("differs because", 0) == 0 || v == "no comparison")
          << rows[r][0] << ": " << v;
    }
  }
}

// Every "(M vs P, within|tolerance +-T)" verdict in every table: "reproduced" only
// when |M - P| <= T, "higher"/"lower"/"differs" only when it is not.
TEST_F(QuickPaperBench, EveryVerdictAgreesWithItsNumbers) {
  ASSERT_TRUE(report_summary->ok()) << report_summary->error();
  const std::regex form(
      R"(^(reproduced|not reproduced: higher|not reproduced: lower|differs because .*) \((-?[0-9.]+) vs (-?[0-9.]+), (within|tolerance) \+-([0-9.]+)\)$)");
  int checked = 0;
  for (const auto& entry : std::filesystem::directory_iterator(*report_dir)) {
    if (entry.path().extension() != ".csv") continue;
    const auto rows = read_csv(entry.path());
    for (size_t r = 1; r < rows.size(); ++r) {
      for (const std::string& cell : rows[r]) {
        std::smatch m;
        if (!std::regex_match(cell, m, form)) continue;
        const double measured = std::stod(m[2]);
        const double paper = std::stod(m[3]);
        const double tolerance = std::stod(m[5]);
        const double slack = 0.011;  // the printed numbers are rounded
        const std::string kind = m[1];
        if (kind == "reproduced") {
          EXPECT_EQ(m[4], "within") << cell;
          EXPECT_LE(std::abs(measured - paper), tolerance + slack) << entry.path() << ": " << cell;
        } else {
          EXPECT_EQ(m[4], "tolerance") << cell;
          EXPECT_GE(std::abs(measured - paper), tolerance - slack) << entry.path() << ": " << cell;
          if (kind == "not reproduced: higher") {
            EXPECT_GT(measured, paper) << cell;
          }
          if (kind == "not reproduced: lower") {
            EXPECT_LT(measured, paper) << cell;
          }
        }
        ++checked;
      }
    }
  }
  EXPECT_GE(checked, 10);
}

// The defect of issue 14: "no extra error (Q_e within 0.25)" for 36.75 -> 21.83.
TEST_F(QuickPaperBench, ObstacleVerdictsAgreeWithTheirNumbers) {
  ASSERT_TRUE(report_summary->ok()) << report_summary->error();
  const auto rows = read_csv(*report_dir / "obstacles.csv");
  ASSERT_GE(rows.size(), 3u);
  const std::regex form(
      R"(^(no significant change|worse|lower than without it) \(dQ_e ([+-][0-9.]+), (within|beyond) \+-([0-9.]+)(;.*)?\)$)");
  int checked = 0;
  for (size_t c = 0; c < rows[0].size(); ++c) {
    if (rows[0][c].find("vs no obstacle") == std::string::npos) continue;
    EXPECT_EQ(rows[1][c], "baseline");
    for (size_t r = 2; r < rows.size(); ++r) {
      std::smatch m;
      ASSERT_TRUE(std::regex_match(rows[r][c], m, form)) << rows[r][c];
      const double d = std::stod(m[2]);
      const double tolerance = std::stod(m[4]);
      if (m[1] == "no significant change") {
        EXPECT_LE(std::abs(d), tolerance + 0.006) << rows[r][c];
      } else {
        EXPECT_GT(std::abs(d), tolerance - 0.006) << rows[r][c];
        EXPECT_EQ(m[1] == "worse", d > 0) << rows[r][c];
      }
      ++checked;
    }
  }
  EXPECT_GE(checked, 4);
}

// The obstacle-free row of the obstacle table is the grid's pcL 1 % / pcc 1 % cell:
// the same seeds, so the same Q_e (one seed here: pooled and per-seed means agree).
TEST_F(QuickPaperBench, ObstacleBaselineIsTheGridsSameCondition) {
  ASSERT_TRUE(report_summary->ok()) << report_summary->error();
  const auto grid = read_csv(*report_dir / "sim_grid.csv");
  const auto obstacles = read_csv(*report_dir / "obstacles.csv");
  // The default column runs the default's Algorithm 4 form, labelled room_preset.
  for (const std::string label : {"paper_preset", "room_preset"}) {
    std::string grid_qe, obstacle_qe;
    for (size_t c = 0; c < grid[0].size(); ++c) {
      if (grid[0][c] == label + ": Q_e mean") {
        for (size_t r = 1; r < grid.size(); ++r) {
          if (grid[r][0] == "1" && grid[r][1] == "1") grid_qe = grid[r][c];
        }
      }
    }
    for (size_t c = 0; c < obstacles[0].size(); ++c) {
      if (obstacles[0][c] == label + ": Q_e") obstacle_qe = obstacles[1][c];
    }
    ASSERT_FALSE(grid_qe.empty()) << label;
    EXPECT_EQ(grid_qe, obstacle_qe) << label;
  }
  EXPECT_NE(read_file(*report_dir / "report.md").find("(the same runs)"), std::string::npos);
}

TEST_F(QuickPaperBench, NoMarkdownTableIsWiderThanTenColumns) {
  ASSERT_TRUE(report_summary->ok()) << report_summary->error();
  std::stringstream report(read_file(*report_dir / "report.md"));
  int tables = 0;
  for (std::string line; std::getline(report, line);) {
    if (line.rfind("| --- |", 0) == 0) {
      ++tables;
      EXPECT_LE(count_cells(line), kMaxMarkdownColumns) << line;
    }
  }
  EXPECT_GE(tables, 10);
}

TEST_F(QuickPaperBench, FiguresHaveAxisTitlesLegendAndNoOverlappingText) {
  ASSERT_TRUE(report_summary->ok()) << report_summary->error();
  int figures = 0;
  for (const auto& entry : std::filesystem::directory_iterator(*report_dir)) {
    if (entry.path().extension() != ".svg") continue;
    const std::string svg = read_file(entry.path());
    ++figures;
    EXPECT_NE(svg.find("class=\"axes\""), std::string::npos) << entry.path();
    EXPECT_NE(svg.find("class=\"legend\""), std::string::npos) << entry.path();
    const std::vector<TextBox> boxes = svg_text_boxes(svg);
    // Axis titles with units and a legend (tests/support/figure_check.h); map
    // figures also carry a scale bar.
    EXPECT_EQ(testing::figure_defects(svg), "") << entry.path();
    const bool metric = svg.find(">x [m]</text>") != std::string::npos &&
                        svg.find(">y [m]</text>") != std::string::npos;
    if (metric) {
      EXPECT_NE(svg.find("class=\"scale-bar\""), std::string::npos) << entry.path();
    }
    const auto overlap = first_overlap(boxes);
    EXPECT_FALSE(overlap.has_value()) << entry.path() << ": '" << overlap->first.text
                                      << "' overlaps '" << overlap->second.text << "'";
  }
  EXPECT_GE(figures, 6);
}

TEST_F(QuickPaperBench, TablesParseWithFiniteNumbers) {
  ASSERT_TRUE(report_summary->ok()) << report_summary->error();
  for (const char* name :
       {"headline_accuracy", "sim_grid", "table2_population", "table3_fov", "lab_maps",
        "table4_odometry", "table5_optimizers", "obstacles", "convergence", "summary"}) {
    const auto rows = read_csv(*report_dir / (std::string(name) + ".csv"));
    ASSERT_GE(rows.size(), 2u) << name;
    for (size_t r = 1; r < rows.size(); ++r) {
      ASSERT_EQ(rows[r].size(), rows[0].size()) << name << " row " << r;
      for (size_t c = 0; c < rows[r].size(); ++c) {
        EXPECT_TRUE(numeric_cell_is_finite(rows[r][c]))
            << name << " row " << r << " column '" << rows[0][c] << "': " << rows[r][c];
      }
    }
  }
}

TEST_F(QuickPaperBench, WritesFigures) {
  ASSERT_TRUE(report_summary->ok()) << report_summary->error();
  const std::string plot = read_file(*report_dir / "fig12_convergence_paper.svg");
  EXPECT_NE(plot.find("<polyline"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(*report_dir / "sim_grid_pcl5_pcc5_default.svg"));
}

TEST_F(QuickPaperBench, SameSeedSameNumbers) {
  ASSERT_TRUE(report_summary->ok()) << report_summary->error();
  const std::filesystem::path again = *report_dir / "again";
  PaperBenchOptions options;
  options.quick = true;
  options.seeds = 1;
  options.seed = 7;
  options.out_dir = again;
  options.progress = nullptr;
  ASSERT_TRUE(run_paper_bench(options).ok());
  // sim_grid and obstacles hold no timings.
  EXPECT_EQ(read_file(again / "sim_grid.csv"), read_file(*report_dir / "sim_grid.csv"));
  EXPECT_EQ(read_file(again / "obstacles.csv"), read_file(*report_dir / "obstacles.csv"));
}

TEST(PaperBench, RejectsAnUnknownPreset) {
  PaperBenchOptions options;
  options.quick = true;
  options.presets = {"fastest"};
  options.progress = nullptr;
  const Result<PaperBenchSummary> result = run_paper_bench(options);
  ASSERT_FALSE(result.ok());
  EXPECT_NE(result.error().find("fastest"), std::string::npos);
}

TEST(PaperReference, LoadsTheRepositoryFile) {
  const Result<PaperReference> reference = PaperReference::load(default_reference_path());
  ASSERT_TRUE(reference.ok()) << reference.error();
  ASSERT_TRUE(reference->find("sim.qe.pcl5_pcc5").has_value());
  EXPECT_FALSE(reference->find("no.such.key").has_value());
}

TEST(PaperReference, NamesTheKeyOfABadEntry) {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("psoloc-ref-" + std::to_string(::getpid()));
  std::ofstream(path) << "values:\n  a.b: {value: abc}\n";
  const Result<PaperReference> reference = PaperReference::load(path);
  std::filesystem::remove(path);
  ASSERT_FALSE(reference.ok());
  EXPECT_NE(reference.error().find("a.b"), std::string::npos);
}

TEST(ReportWriter, QuotesCsvFieldsAndFormatsNumbers) {
  EXPECT_EQ(csv_field("plain"), "plain");
  EXPECT_EQ(csv_field("a,b"), "\"a,b\"");
  EXPECT_EQ(csv_field("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(fixed(2.256, 2), "2.26");
  EXPECT_EQ(fixed(std::nan(""), 2), "n/a");
}

TEST(Verdict, ReproducedOnlyWithinTheStatedTolerance) {
  EXPECT_DOUBLE_EQ(reproduction_tolerance(2.0, 0.0), 2.0 * kReproducedRelative);
  EXPECT_DOUBLE_EQ(reproduction_tolerance(0.0, 5.0), 5.0);
  EXPECT_EQ(reproduction_verdict(2.31, 2.25, 0.56, 2), "reproduced (2.31 vs 2.25, within +-0.56)");
  EXPECT_EQ(reproduction_verdict(16.05, 2.25, 0.56, 2),
            "not reproduced: higher (16.05 vs 2.25, tolerance +-0.56)");
  EXPECT_EQ(reproduction_verdict(0.79, 2.25, 0.56, 2),
            "not reproduced: lower (0.79 vs 2.25, tolerance +-0.56)");
  EXPECT_EQ(reproduction_verdict(0.79, 2.25, 0.56, 2, "the lab"),
            "differs because the lab (0.79 vs 2.25, tolerance +-0.56)");
  // A cause never overrides a reproduction.
  EXPECT_EQ(reproduction_verdict(2.3, 2.25, 0.56, 2, "the lab").rfind("reproduced", 0), 0u);
  EXPECT_EQ(reproduction_verdict(std::nan(""), 2.25, 0.56, 2), "no comparison");
}

TEST(ReportWriter, SplitsAWideTableIntoGroupsAndFillsPlaceholders) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("psoloc_report_split_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  ReportWriter report(dir);
  report.placeholder("top");
  ReportTable wide{"wide", {"key", "paper a", "paper b"}, {{"k1", "1", "2"}}};
  for (const char* group : {"g1", "g2"}) {
    for (int i = 0; i < 5; ++i) {
      wide.headers.push_back(std::string(group) + ": c" + std::to_string(i));
      wide.rows[0].push_back(std::string(group) + "v" + std::to_string(i));
    }
  }
  report.table(wide);
  ReportTable narrow{"narrow", {"a", "b"}, {{"1", "2"}}};
  EXPECT_FALSE(report.finish().ok());  // "top" not filled yet
  report.fill("top", report.table_markdown(narrow));
  ASSERT_TRUE(report.finish().ok());
  const std::string md = read_file(dir / "report.md");
  EXPECT_EQ(md.find("psoloc:fill"), std::string::npos);
  EXPECT_LT(md.find("| a | b |"), md.find("| key |"));
  // Shared (key + paper), then g1 and g2 each with the key: 3, 6 and 6 columns.
  EXPECT_NE(md.find("| key | paper a | paper b |"), std::string::npos) << md;
  EXPECT_NE(md.find("**g1**"), std::string::npos) << md;
  EXPECT_NE(md.find("| key | c0 | c1 | c2 | c3 | c4 |\n"), std::string::npos) << md;
  EXPECT_NE(md.find("| k1 | g2v0 | g2v1 |"), std::string::npos) << md;
  // The CSV keeps every column.
  EXPECT_EQ(read_csv(dir / "wide.csv")[0].size(), 13u);
  // A wide table without groups cannot be split: shown whole, never dropped.
  ReportWriter plain(dir / "plain");
  std::filesystem::create_directories(dir / "plain");
  ReportTable flat{"flat", {}, {{}}};
  for (int i = 0; i < 12; ++i) {
    // Appends only: GCC 12 warns (-Wrestrict, a false positive) on "x" + str chains.
    flat.headers.push_back(std::string("h").append(std::to_string(i)));
    flat.rows[0].push_back(std::string("v").append(std::to_string(i)));
  }
  plain.table(flat);
  EXPECT_NE(plain.markdown().find("| v0 | v1 |"), std::string::npos) << plain.markdown();
  EXPECT_NE(plain.markdown().find("| v11 |"), std::string::npos) << plain.markdown();
  std::filesystem::remove_all(dir);
}

TEST(Progress, FormatsDoneTotalRateAndEta) {
  const std::string line = Progress::format_line("grid", 5, 10, 2.0, false);
  EXPECT_NE(line.find("5/10"), std::string::npos) << line;
  EXPECT_NE(line.find("2.50/s"), std::string::npos) << line;
  EXPECT_NE(line.find("ETA 00:02"), std::string::npos) << line;
  EXPECT_NE(Progress::format_line("grid", 5, 10, 2.0, true).find("[####"), std::string::npos);
}

}  // namespace
}  // namespace psoloc
