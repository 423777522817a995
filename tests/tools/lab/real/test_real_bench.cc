// `psoloc-lab bench real --quick` in process on a short Intel slice: the report has
// its sections, every table's CSV parses with numbers in range, the figures are
// SVG, and a missing data directory is a clear error. Skips without the dataset.

#include "tools/lab/real/real_bench.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/figure_check.h"
#include "tests/support/shared_data.h"
#include "tools/psoloc/render/text_box.h"

namespace psoloc {
namespace {

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

// Rows of a CSV without quoted commas (the bench's tables have none).
std::vector<std::vector<std::string>> read_csv(const std::filesystem::path& path) {
  std::vector<std::vector<std::string>> rows;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> fields;
    std::stringstream ss(line);
    std::string field;
    while (std::getline(ss, field, ',')) fields.push_back(field);
    rows.push_back(fields);
  }
  return rows;
}

// "12.5 %" -> 12.5, "3 / 40" -> 3, "0.0361" -> 0.0361; false when not a number.
bool leading_number(const std::string& text, double* value) {
  try {
    size_t used = 0;
    *value = std::stod(text, &used);
    return used > 0;
  } catch (...) {
    return false;
  }
}

size_t column(const std::vector<std::string>& header, const std::string& name) {
  for (size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name) return i;
  }
  ADD_FAILURE() << "no column " << name;
  return 0;
}

TEST(RealBench, QuickRunWritesAParsableReport) {
  PSOLOC_REQUIRE_SHARED_FILE("data/kuemmerle_slam_benchmark/intel.clf.xz");
  PSOLOC_REQUIRE_SHARED_FILE("data/stachniss_gfs_corrected/intel-corrected.log.gz");
  PSOLOC_REQUIRE_SHARED_FILE("data/reference_poses/intel.gfs_reference.txt");
  const std::filesystem::path out =
      std::filesystem::temp_directory_path() / ("psoloc-bench-real-" + std::to_string(getpid()));
  std::filesystem::remove_all(out);
  RealBenchOptions options;
  options.quick = true;
  options.data_dir = ::psoloc::testing::shared_file("data");
  options.out_dir = out;
  options.progress = nullptr;
  Result<RealBenchSummary> summary = run_real_bench(options);
  ASSERT_TRUE(summary.ok()) << summary.error();
  EXPECT_EQ(summary->report_path, out / "real.md");

  const std::string report = read_text(out / "real.md");
  for (const char* section : {"# Real data", "## Maps", "## Tracking",
                              "## Global localization from anywhere", "## Figures"}) {
    EXPECT_THAT(report, ::testing::HasSubstr(section));
  }
  EXPECT_THAT(report, ::testing::HasSubstr("real/intel_trajectories.svg"));

  // Tracking: one row per method, numbers in range.
  const auto tracking = read_csv(out / "real" / "tracking.csv");
  ASSERT_EQ(tracking.size(), 3u);  // header + PSO-ALM + MCL
  const size_t coverage = column(tracking[0], "coverage");
  const size_t cpu = column(tracking[0], "CPU per scan [ms]");
  const size_t rel = column(tracking[0], "rel. trans. err mean [m]");
  for (size_t r = 1; r < tracking.size(); ++r) {
    ASSERT_EQ(tracking[r].size(), tracking[0].size());
    EXPECT_EQ(tracking[r][0], "intel");
    double v = 0.0;
    ASSERT_TRUE(leading_number(tracking[r][coverage], &v)) << tracking[r][coverage];
    EXPECT_GE(v, 0.0);
    EXPECT_LE(v, 100.0);
    ASSERT_TRUE(leading_number(tracking[r][cpu], &v)) << tracking[r][cpu];
    EXPECT_GT(v, 0.0);
    if (leading_number(tracking[r][rel], &v)) {
      EXPECT_GE(v, 0.0);
    }
  }

  // Global: one row per method; counts add up to the starts.
  const auto global = read_csv(out / "real" / "global.csv");
  ASSERT_EQ(global.size(), 4u);  // header + PSO-ALM + MCL + hybrid
  const size_t starts = column(global[0], "starts");
  const size_t wrong = column(global[0], "wrong fixes");
  const size_t none = column(global[0], "no fix");
  const size_t success = column(global[0], "success");
  for (size_t r = 1; r < global.size(); ++r) {
    double n = 0.0, w = 0.0, f = 0.0, s = 0.0;
    ASSERT_TRUE(leading_number(global[r][starts], &n));
    ASSERT_TRUE(leading_number(global[r][wrong], &w));
    ASSERT_TRUE(leading_number(global[r][none], &f));
    ASSERT_TRUE(leading_number(global[r][success], &s));
    EXPECT_EQ(n, 3.0);
    EXPECT_LE(w + f, n);
    EXPECT_GE(s, 0.0);
    EXPECT_LE(s, 100.0);
  }
  const auto trials = read_csv(out / "real" / "global_trials.csv");
  EXPECT_EQ(trials.size(), 1u + 3u * 3u);

  for (const char* figure : {"intel_trajectories.svg", "intel_error.svg"}) {
    const std::string svg = read_text(out / "real" / figure);
    EXPECT_THAT(svg, ::testing::HasSubstr("<svg")) << figure;
    EXPECT_THAT(svg, ::testing::HasSubstr("</svg>")) << figure;
    // The figure style of issue 14: axes, a legend, no text on top of other text.
    EXPECT_THAT(svg, ::testing::HasSubstr("class=\"axes\"")) << figure;
    EXPECT_THAT(svg, ::testing::HasSubstr("class=\"legend\"")) << figure;
    EXPECT_EQ(testing::figure_defects(svg), "") << figure;
    EXPECT_FALSE(first_overlap(svg_text_boxes(svg)).has_value()) << figure;
  }
  std::filesystem::remove_all(out);
}

TEST(RealBench, MissingDataIsAClearError) {
  RealBenchOptions options;
  options.quick = true;
  options.data_dir = "/nonexistent/psoloc-data";
  options.out_dir = std::filesystem::temp_directory_path() /
                    ("psoloc-bench-real-missing-" + std::to_string(getpid()));
  options.progress = nullptr;
  Result<RealBenchSummary> summary = run_real_bench(options);
  ASSERT_FALSE(summary.ok());
  EXPECT_THAT(summary.error(), ::testing::HasSubstr("/nonexistent/psoloc-data"));
  EXPECT_THAT(summary.error(), ::testing::HasSubstr("not found"));
  std::filesystem::remove_all(options.out_dir);
}

}  // namespace
}  // namespace psoloc
