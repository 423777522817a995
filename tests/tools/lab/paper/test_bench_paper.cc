// The quick paper bench, in process: every section is present, every table's CSV
// parses with finite numbers, and the same seed gives the same numbers.

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tools/lab/paper/paper_bench.h"
#include "tools/lab/paper/paper_reference.h"
#include "tools/lab/report/report_writer.h"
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
       {"## 1. Simulation grid", "## 2. Population and iterations", "## 3. Field of view",
        "## 4. Odometry vs. PSO-ALM", "## 5. Optimizers with and without ALM", "## 6. Obstacles",
        "## 7. Convergence", "## Where psoloc loses to the paper", "Machine: "}) {
    EXPECT_NE(report.find(section), std::string::npos) << section;
  }
  EXPECT_EQ(report.find("**ERROR**"), std::string::npos);
}

TEST_F(QuickPaperBench, TablesParseWithFiniteNumbers) {
  ASSERT_TRUE(report_summary->ok()) << report_summary->error();
  for (const char* name : {"sim_grid", "table2_population", "table3_fov", "table4_odometry",
                           "table5_optimizers", "obstacles", "convergence"}) {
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

TEST_F(QuickPaperBench, ComparesWithThePaperInWords) {
  ASSERT_TRUE(report_summary->ok()) << report_summary->error();
  const auto rows = read_csv(*report_dir / "sim_grid.csv");
  // The 5 % / 5 % row has a paper number, so both presets get a verdict.
  int verdicts = 0;
  for (size_t c = 0; c < rows[0].size(); ++c) {
    if (rows[0][c].find("vs paper") == std::string::npos) continue;
    const std::string& v = rows[1][c];
    EXPECT_TRUE(v == "beats the paper" || v == "does NOT beat the paper" || v == "ties the paper")
        << v;
    ++verdicts;
  }
  EXPECT_EQ(verdicts, 2);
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

TEST(ReportWriter, QuotesCsvFieldsAndComparesLowerIsBetter) {
  EXPECT_EQ(csv_field("plain"), "plain");
  EXPECT_EQ(csv_field("a,b"), "\"a,b\"");
  EXPECT_EQ(csv_field("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(compare_to_paper(1.0, 2.0), "beats the paper");
  EXPECT_EQ(compare_to_paper(3.0, 2.0), "does NOT beat the paper");
  EXPECT_EQ(compare_to_paper(2.0, 2.0), "ties the paper");
  EXPECT_EQ(fixed(2.256, 2), "2.26");
  EXPECT_EQ(fixed(std::nan(""), 2), "n/a");
}

TEST(ReportWriter, LossesSectionListsEveryLosingRowPerColumn) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("psoloc_report_losses_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  ReportWriter report(dir);
  report.table({"t5",
                {"OA", "paper LM %", "a: LM %", "a: vs paper", "b: vs paper"},
                {{"GA", "48", "70", "does NOT beat the paper", "beats the paper"},
                 {"GEO", "80", "90", "does NOT beat the paper", "does NOT beat the paper"},
                 {"PSO", "60", "0", "beats the paper", "ties the paper"}}});
  report.losses_section("Losses");
  ASSERT_TRUE(report.finish().ok());
  const std::string md = read_file(dir / "report.md");
  EXPECT_NE(md.find("## Losses"), std::string::npos) << md;
  EXPECT_NE(md.find("**a** does NOT beat the paper in 2 rows: t5: (OA GA), (OA GEO)."),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("**b** does NOT beat the paper in 1 row: t5: (OA GEO)."), std::string::npos)
      << md;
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
