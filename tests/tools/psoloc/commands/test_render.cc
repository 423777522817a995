// `psoloc render` of a whole run, through its command line: simulate a log with
// TRUEPOS, localize it with a report and a TUM trajectory, render both. The
// figure must show the true and the estimated path, the verified poses, the
// chosen footprints and scans, metric axes, a legend, and no overlapping text.

#include <gtest/gtest.h>
#include <CLI/CLI.hpp>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "core/io/hypotheses_csv.h"
#include "tools/psoloc/commands/commands.h"
#include "tools/psoloc/render/text_box.h"
#include "tools/psoloc/run/command_error.h"

namespace psoloc {
namespace {

void run_cli(const std::vector<std::string>& args) {
  CLI::App app{"psoloc"};
  add_localize_command(app);
  add_simulate_command(app);
  add_render_command(app);
  std::vector<const char*> argv{"psoloc"};
  for (const std::string& a : args) argv.push_back(a.c_str());
  app.parse(static_cast<int>(argv.size()), argv.data());
}

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

size_t count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t i = text.find(what); i != std::string::npos; i = text.find(what, i + 1)) ++n;
  return n;
}

class RenderCommandTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir = new std::filesystem::path(std::filesystem::temp_directory_path() /
                                    ("psoloc_render_cmd_" + std::to_string(::getpid())));
    std::filesystem::create_directories(*dir);
    run_cli({"simulate", "--out", (*dir / "robot.log").string(), "--map-out",
             (*dir / "room.yaml").string(), "--pcl", "1", "--seed", "3", "--steps-between",
             "3"});  // 25 scans: the default verifies after several (7 give none)
    run_cli({"localize", "--map", (*dir / "room.yaml").string(), "--log",
             (*dir / "robot.log").string(), "--out", (*dir / "traj.tum").string(), "--report",
             (*dir / "scans.csv").string()});
  }
  static void TearDownTestSuite() {
    std::error_code ec;
    std::filesystem::remove_all(*dir, ec);
    delete dir;
  }
  static std::filesystem::path* dir;
};

std::filesystem::path* RenderCommandTest::dir = nullptr;

TEST_F(RenderCommandTest, ReportRunShowsPathsPosesFootprintsAndLegend) {
  const std::string out = (*dir / "run.svg").string();
  run_cli({"render", "--map", (*dir / "room.yaml").string(), "--log", (*dir / "robot.log").string(),
           "--report", (*dir / "scans.csv").string(), "--scans", "0,3", "--out", out});
  const std::string svg = read_text(out);
  ASSERT_FALSE(svg.empty());
  for (const char* legend : {">true path (TRUEPOS)</text>", ">estimated path</text>",
                             ">verified pose (LOCALIZED)</text>", ">true footprint</text>",
                             ">estimated footprint</text>", ">x [m]</text>", ">y [m]</text>"}) {
    EXPECT_NE(svg.find(legend), std::string::npos) << legend;
  }
  EXPECT_NE(svg.find(">scan 3"), std::string::npos);
  EXPECT_NE(svg.find("scans LOCALIZED</text>"), std::string::npos);
  // Two paths (true, estimated), markers for the verified poses.
  EXPECT_GE(count(svg, "<polyline"), 2u);
  EXPECT_GE(count(svg, "class=\"marker\""), 5u);
  const auto overlap = first_overlap(svg_text_boxes(svg));
  EXPECT_FALSE(overlap.has_value())
      << "'" << overlap->first.text << "' overlaps '" << overlap->second.text << "'";
}

TEST_F(RenderCommandTest, ReportDrawsTheHypothesesOfTheChosenScansWithTheirEllipses) {
  // localize --report wrote the hypotheses beside the report.
  const Result<std::vector<HypothesisRow>> rows =
      read_hypotheses_csv(hypotheses_csv_path(*dir / "scans.csv"));
  ASSERT_TRUE(rows.ok()) << rows.error();
  // The scan with the most hypotheses (the default starts AMBIGUOUS in this room).
  std::map<size_t, size_t> per_scan;
  std::map<size_t, size_t> with_covariance;
  for (const HypothesisRow& r : *rows) {
    ++per_scan[r.scan];
    if (r.covariance) ++with_covariance[r.scan];
  }
  ASSERT_FALSE(per_scan.empty());
  const auto most =
      std::max_element(per_scan.begin(), per_scan.end(),
                       [](const auto& a, const auto& b) { return a.second < b.second; });
  ASSERT_GE(most->second, 2u) << "no scan of the run has two hypotheses to draw";
  const std::string out = (*dir / "hypotheses.svg").string();
  run_cli({"render", "--map", (*dir / "room.yaml").string(), "--log", (*dir / "robot.log").string(),
           "--report", (*dir / "scans.csv").string(), "--scans", std::to_string(most->first),
           "--out", out});
  const std::string svg = read_text(out);
  // Every hypothesis of that scan is a hollow marker in the hypotheses groups.
  size_t markers = 0;
  for (size_t at = svg.find("<g class=\"hypotheses\">"); at != std::string::npos;
       at = svg.find("<g class=\"hypotheses\">", at + 1)) {
    const std::string group = svg.substr(at, svg.find("</g>", at) - at);
    markers += count(group, "class=\"marker\"");
    EXPECT_EQ(group.find("class=\"marker\"") == std::string::npos ||
                  group.find("fill=\"white\"") != std::string::npos,
              true)
        << "hypothesis markers are hollow";
  }
  EXPECT_EQ(markers, most->second);
  EXPECT_NE(svg.find(">hypothesis, share"), std::string::npos);
  // One ellipse per hypothesis with a covariance, plus the estimate's when it has one.
  EXPECT_GE(count(svg, "<ellipse"), with_covariance[most->first]);
  if (with_covariance[most->first] > 0) {
    EXPECT_NE(svg.find(">95 % position ellipse of a hypothesis</text>"), std::string::npos);
  }
  const auto overlap = first_overlap(svg_text_boxes(svg));
  EXPECT_FALSE(overlap.has_value())
      << "'" << overlap->first.text << "' overlaps '" << overlap->second.text << "'";
}

TEST_F(RenderCommandTest, TrajectoryAndStrideWork) {
  const std::string out = (*dir / "traj.svg").string();
  run_cli({"render", "--map", (*dir / "room.yaml").string(), "--log", (*dir / "robot.log").string(),
           "--traj", (*dir / "traj.tum").string(), "--stride", "2", "--robot-radius", "0.3",
           "--out", out});
  const std::string svg = read_text(out);
  EXPECT_NE(svg.find(">estimated path</text>"), std::string::npos);
  EXPECT_NE(svg.find("footprint radius 0.30 m"), std::string::npos);
  // A stride draws no scan endpoints (they would bury the map).
  EXPECT_EQ(svg.find("scan endpoints"), std::string::npos);
  EXPECT_FALSE(first_overlap(svg_text_boxes(svg)).has_value());
}

TEST_F(RenderCommandTest, RefusesAScanBeyondTheLog) {
  EXPECT_THROW(
      run_cli({"render", "--map", (*dir / "room.yaml").string(), "--log",
               (*dir / "robot.log").string(), "--scans", "99", "--out", (*dir / "x.svg").string()}),
      CommandError);
}

}  // namespace
}  // namespace psoloc
