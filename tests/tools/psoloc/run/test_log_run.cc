// run_log's outputs: TUM holds only LOCALIZED poses (plus UNVERIFIED with --all),
// the CSV carries status, hypothesis count and the covariance's sigmas, and
// --per-scan prints the hypothesis count.

#include "tools/psoloc/run/log_run.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/eval/trajectory_eval.h"
#include "core/io/hypotheses_csv.h"
#include "core/sim/simulation.h"

namespace psoloc {
namespace {

// Replays scripted results, one per scan, whatever the scan.
class ScriptedLocalizer final : public Localizer {
 public:
  explicit ScriptedLocalizer(std::vector<LocalizationResult> script) : script_(std::move(script)) {}
  LocalizationResult process(const Scan&, const Pose2&) override { return script_.at(next_++); }
  void reset() override { next_ = 0; }

 private:
  std::vector<LocalizationResult> script_;
  size_t next_ = 0;
};

LocalizationResult with_pose(LocalizationStatus status, double x) {
  LocalizationResult r;
  r.status = status;
  r.has_pose = true;
  r.pose = Pose2(x, 1.0, 0.1);
  return r;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  std::string cell;
  while (std::getline(in, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

class LogRunOutputs : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        std::filesystem::temp_directory_path() / ("psoloc_log_run_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
    Result<SimulationResult> sim = run_simulation(SimulationConfig{});
    ASSERT_TRUE(sim.ok()) << sim.error();
    log_ = sim->log;
    log_.scans.resize(4);

    LocalizationResult localized = with_pose(LocalizationStatus::kLocalized, 1.0);
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
    covariance.diagonal() << 0.04, 0.09, 0.0004;  // sigma 0.2 m, 0.3 m, 0.02 rad
    localized.covariance = covariance;
    localized.hypotheses.push_back({localized.pose, covariance, 5.0, 1.0});
    LocalizationResult ambiguous = with_pose(LocalizationStatus::kAmbiguous, 2.0);
    ambiguous.hypotheses.push_back({Pose2(2.0, 1.0, 0.1), covariance, 1.0, 0.5});
    ambiguous.hypotheses.push_back({Pose2(3.0, 2.0, -3.0), covariance, 1.0, 0.5});
    LocalizationResult waiting;  // NEED_MORE_DATA, no pose
    script_ = {waiting, localized, ambiguous, with_pose(LocalizationStatus::kUnverified, 3.0)};
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  LogRun run() {
    ScriptedLocalizer localizer(script_);
    return run_log(localizer, log_);
  }

  std::filesystem::path dir_;
  CarmenLog log_;
  std::vector<LocalizationResult> script_;
};

TEST_F(LogRunOutputs, TumHoldsOnlyLocalizedPoses) {
  RunOutputs outputs;
  outputs.tum_path = dir_ / "traj.tum";
  ASSERT_TRUE(write_run_outputs(run(), outputs).ok());
  Result<Trajectory> tum = read_tum_trajectory(*outputs.tum_path);
  ASSERT_TRUE(tum.ok()) << tum.error();
  ASSERT_EQ(tum->size(), 1u);
  EXPECT_DOUBLE_EQ(tum->front().timestamp_s, log_.scans[1].timestamp_s);
  EXPECT_NEAR(tum->front().pose.x, 1.0, 1e-6);

  outputs.include_unverified = true;  // --all: UNVERIFIED too, AMBIGUOUS still not
  ASSERT_TRUE(write_run_outputs(run(), outputs).ok());
  tum = read_tum_trajectory(*outputs.tum_path);
  ASSERT_TRUE(tum.ok()) << tum.error();
  ASSERT_EQ(tum->size(), 2u);
  EXPECT_NEAR(tum->back().pose.x, 3.0, 1e-6);
}

TEST_F(LogRunOutputs, CsvHasStatusHypothesesAndSigmas) {
  RunOutputs outputs;
  outputs.report_path = dir_ / "scans.csv";
  ASSERT_TRUE(write_run_outputs(run(), outputs).ok());
  std::ifstream in(*outputs.report_path);
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  const std::vector<std::string> header = split(line);
  const auto column = [&](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    EXPECT_NE(it, header.end()) << name << " missing in " << line;
    return static_cast<size_t>(it - header.begin());
  };
  const size_t status = column("status"), hypotheses = column("hypotheses");
  const size_t sx = column("sigma_x"), sy = column("sigma_y"), st = column("sigma_theta");
  std::vector<std::vector<std::string>> rows;
  while (std::getline(in, line)) rows.push_back(split(line));
  ASSERT_EQ(rows.size(), 4u);
  for (const auto& row : rows) ASSERT_EQ(row.size(), header.size());
  EXPECT_EQ(rows[0][status], "NEED_MORE_DATA");
  EXPECT_EQ(rows[1][status], "LOCALIZED");
  EXPECT_EQ(rows[2][status], "AMBIGUOUS");
  EXPECT_EQ(rows[0][hypotheses], "0");
  EXPECT_EQ(rows[1][hypotheses], "1");
  EXPECT_EQ(rows[2][hypotheses], "2");
  EXPECT_NEAR(std::stod(rows[1][sx]), 0.2, 1e-9);
  EXPECT_NEAR(std::stod(rows[1][sy]), 0.3, 1e-9);
  EXPECT_NEAR(std::stod(rows[1][st]), 0.02, 1e-9);
  EXPECT_EQ(rows[0][sx], "");  // no covariance, no sigma
  EXPECT_EQ(rows[3][st], "");
}

TEST_F(LogRunOutputs, ReportHasTheHypothesesBesideIt) {
  RunOutputs outputs;
  outputs.report_path = dir_ / "scans.csv";
  ASSERT_TRUE(write_run_outputs(run(), outputs).ok());
  const Result<std::vector<HypothesisRow>> rows =
      read_hypotheses_csv(dir_ / "scans.hypotheses.csv");
  ASSERT_TRUE(rows.ok()) << rows.error();
  // Scan 1 has one hypothesis, scan 2 two; the others none.
  ASSERT_EQ(rows->size(), 3u);
  EXPECT_EQ((*rows)[0].scan, log_.scans[1].index);
  EXPECT_EQ((*rows)[1].scan, log_.scans[2].index);
  EXPECT_EQ((*rows)[2].rank, 2u);
  EXPECT_NEAR((*rows)[2].pose.x, 3.0, 1e-6);
  EXPECT_NEAR((*rows)[2].share, 0.5, 1e-9);
  ASSERT_TRUE((*rows)[2].covariance.has_value());
  EXPECT_NEAR((*(*rows)[2].covariance)(1, 1), 0.09, 1e-9);
}

TEST_F(LogRunOutputs, PerScanPrintsTheHypothesisCount) {
  const std::filesystem::path text = dir_ / "per_scan.txt";
  std::FILE* f = std::fopen(text.c_str(), "w");
  ASSERT_NE(f, nullptr);
  print_run_summary(run(), f, true);
  std::fclose(f);
  std::ifstream in(text);
  std::string header;
  ASSERT_TRUE(std::getline(in, header));
  EXPECT_NE(header.find("hyp"), std::string::npos) << header;
  std::string line;
  std::vector<std::string> lines;
  while (std::getline(in, line)) lines.push_back(line);
  ASSERT_GE(lines.size(), 3u);
  std::istringstream ambiguous(lines[2]);
  std::string scan, timestamp, status, count;
  ambiguous >> scan >> timestamp >> status >> count;
  EXPECT_EQ(status, "AMBIGUOUS");
  EXPECT_EQ(count, "2");
}

// A scan a server refused: the CSV's last column and the --per-scan line say why, and
// the summary counts it.
TEST_F(LogRunOutputs, ARejectedScanShowsItsReasonInTheCsvAndPerScan) {
  LocalizationResult rejected;
  rejected.status = LocalizationStatus::kRejected;
  rejected.rejection =
      "scan.lasers[0].range_max is 200000, must be > range_min (0.1) and <= 100000";
  script_[3] = rejected;

  RunOutputs outputs;
  outputs.report_path = dir_ / "scans.csv";
  ASSERT_TRUE(write_run_outputs(run(), outputs).ok());
  std::ifstream in(*outputs.report_path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), 5u);
  EXPECT_EQ(split(lines[0]).back(), "rejection");
  EXPECT_EQ(split(lines[1]).back(), "");  // not rejected: empty
  EXPECT_NE(lines[4].find(",REJECTED,"), std::string::npos) << lines[4];
  const std::string quoted = ",\"" + rejected.rejection + "\"";  // RFC 4180: it has commas
  ASSERT_GE(lines[4].size(), quoted.size());
  EXPECT_EQ(lines[4].substr(lines[4].size() - quoted.size()), quoted) << lines[4];

  const std::filesystem::path text = dir_ / "per_scan.txt";
  std::FILE* f = std::fopen(text.c_str(), "w");
  ASSERT_NE(f, nullptr);
  print_run_summary(run(), f, true);
  std::fclose(f);
  std::ifstream printed(text);
  std::string all;
  for (std::string line; std::getline(printed, line);) all += line + "\n";
  EXPECT_NE(all.find("REJECTED"), std::string::npos) << all;
  EXPECT_NE(all.find(rejected.rejection), std::string::npos) << all;
  EXPECT_NE(all.find("rejected 1 scans"), std::string::npos) << all;
}

}  // namespace
}  // namespace psoloc

namespace psoloc {
namespace {

// A pair: scan 0 waits (NEED_MORE_DATA), scan 1 is verified and carries scan 0's pose
// as the anchor; --per-scan shows scan 0's line again, verified, when scan 1 arrives.
TEST(LogRunLive, OutcomesArriveAsEachEstimateDoesWithTheAnchorBeforeItsPair) {
  Result<SimulationResult> sim = run_simulation(SimulationConfig{});
  ASSERT_TRUE(sim.ok()) << sim.error();
  CarmenLog log = sim->log;
  log.scans.resize(3);
  LocalizationResult waiting;
  LocalizationResult verified = with_pose(LocalizationStatus::kLocalized, 2.0);
  verified.anchor = AnchorEstimate{log.scans[0].timestamp_s, Pose2(1.0, 1.0, 0.0)};
  ScriptedLocalizer localizer({waiting, verified, with_pose(LocalizationStatus::kLocalized, 3.0)});

  std::vector<std::pair<size_t, bool>> seen;  // (scan index, from anchor) in call order
  std::vector<size_t> progress;
  RunOptions options;
  options.on_outcome = [&](const ScanOutcome& o) {
    seen.emplace_back(o.scan_index, o.pose_from_anchor);
    if (o.pose_from_anchor) {
      EXPECT_EQ(o.result.status, LocalizationStatus::kLocalized);
      EXPECT_NEAR(o.result.pose.x, 1.0, 1e-12);
    }
  };
  options.on_progress = [&](size_t done, size_t) {
    progress.push_back(done);
    EXPECT_EQ(seen.size(), done + (done >= 2 ? 1 : 0));  // the line came before the tick
  };
  const LogRun run = run_log(localizer, log, options);
  EXPECT_EQ(seen, (std::vector<std::pair<size_t, bool>>{{log.scans[0].index, false},
                                                        {log.scans[0].index, true},
                                                        {log.scans[1].index, false},
                                                        {log.scans[2].index, false}}));
  EXPECT_EQ(progress, (std::vector<size_t>{1, 2, 3}));
  EXPECT_FALSE(run.interrupted);
  EXPECT_EQ(run.log_scans, 3u);
}

TEST(LogRunLive, StopEndsTheRunAfterTheScanInProgress) {
  Result<SimulationResult> sim = run_simulation(SimulationConfig{});
  ASSERT_TRUE(sim.ok()) << sim.error();
  CarmenLog log = sim->log;
  log.scans.resize(5);
  ScriptedLocalizer localizer(
      std::vector<LocalizationResult>(5, with_pose(LocalizationStatus::kLocalized, 1.0)));
  std::atomic<bool> stop{false};
  RunOptions options;
  options.stop = &stop;
  options.rate = 1000.0;  // paced, so the stop is also seen while waiting
  options.on_outcome = [&](const ScanOutcome& o) {
    if (o.scan_index == log.scans[1].index) stop = true;  // "Ctrl-C" during scan 1
  };
  const LogRun run = run_log(localizer, log, options);
  EXPECT_TRUE(run.interrupted);
  EXPECT_EQ(run.outcomes.size(), 2u);
  EXPECT_EQ(run.log_scans, 5u);
  const std::filesystem::path text =
      std::filesystem::temp_directory_path() / ("psoloc_interrupted_" + std::to_string(::getpid()));
  std::FILE* f = std::fopen(text.c_str(), "w");
  ASSERT_NE(f, nullptr);
  print_run_summary(run, f);
  std::fclose(f);
  std::ifstream in(text);
  std::stringstream all;
  all << in.rdbuf();
  EXPECT_NE(all.str().find("interrupted after 2 of 5 scans"), std::string::npos) << all.str();
  std::filesystem::remove(text);
}

}  // namespace
}  // namespace psoloc
