// psoloc_robot_loop, the SDK's robot-loop example, run as a user runs it against a real
// psoloc-server with the room it writes: pose_at at control rate between the 6.25 Hz
// estimates, its age growing and resetting, verified poses at the example's own truth,
// and a server restart survived with a new session.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "tests/server/process/server_process.h"
#include "tests/server/server_test_support.h"

namespace psoloc {
namespace {

namespace fs = std::filesystem;
using testing::ChildOptions;
using testing::ChildProcess;
using testing::ServerProcess;

// A wrong place in the example's 6 x 4 m room is metres or tens of degrees away; the
// simulated ranges have 1 cm noise.
constexpr double kPositionToleranceM = 0.1;
constexpr double kHeadingToleranceRad = 0.05;

struct Line {
  std::string kind;  // estimate, pose_at, state, session, ...
  std::vector<std::string> fields;
};

std::vector<Line> parse(const std::string& output) {
  std::vector<Line> lines;
  std::istringstream in(output);
  for (std::string text; std::getline(in, text);) {
    std::istringstream fields(text);
    Line line;
    fields >> line.kind;
    for (std::string f; fields >> f;) line.fields.push_back(f);
    lines.push_back(std::move(line));
  }
  return lines;
}

double angle_error(double a, double b) { return std::abs(std::remainder(a - b, 2.0 * M_PI)); }

// "x y theta truth tx ty ttheta" starting at fields[first]: the pose's error.
void expect_near_truth(const Line& line, size_t first, size_t truth_first, double extra_m = 0.0) {
  const auto num = [&](size_t i) { return std::stod(line.fields.at(i)); };
  const double error_m =
      std::hypot(num(first) - num(truth_first), num(first + 1) - num(truth_first + 1));
  EXPECT_LT(error_m, kPositionToleranceM + extra_m) << line.kind << " at " << line.fields[0];
  EXPECT_LT(angle_error(num(first + 2), num(truth_first + 2)), kHeadingToleranceRad)
      << line.kind << " at " << line.fields[0];
}

class RobotLoop : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing::make_temp_dir("robot_loop");
    ChildOptions write;
    write.argv = {loop_binary(), "--write-map", (dir_ / "room.yaml").string()};
    write.output_file = dir_ / "write.out";
    ASSERT_TRUE(run_to_end(write)) << "--write-map failed";
    start_server();
    ChildOptions put;
    put.argv = {testing::built_binary("bin/psoloc").string(),
                "map",
                "put",
                "--server",
                server_->address(),
                "room",
                (dir_ / "room.yaml").string()};
    put.output_file = dir_ / "put.out";
    ASSERT_TRUE(run_to_end(put)) << "psoloc map put of the example's room failed";
  }
  void TearDown() override {
    loop_.reset();
    server_.reset();
    fs::remove_all(dir_);
  }

  static std::string loop_binary() {
    return testing::built_binary("client/psoloc_robot_loop").string();
  }

  static bool run_to_end(const ChildOptions& options) {
    Result<std::unique_ptr<ChildProcess>> process = ChildProcess::spawn(options);
    if (!process.ok()) return false;
    const auto exit = (*process)->wait_for_exit(std::chrono::seconds(60));
    return exit && exit->exited && exit->code == 0;
  }

  // On an address of its own at first, then on the same address again (a restart);
  // the maps persist in the data directory, the sessions do not.
  void start_server() {
    std::vector<std::string> flags = {"--data-dir", (dir_ / "maps").string()};
    if (!address_.empty()) flags.insert(flags.end(), {"--listen", address_});
    Result<std::unique_ptr<ServerProcess>> server =
        ServerProcess::start(flags, dir_ / ("server" + std::to_string(++starts_) + ".log"));
    ASSERT_TRUE(server.ok()) << server.error();
    server_ = std::move(server).value();
    address_ = server_->address();
  }

  void start_loop(double seconds) {
    ChildOptions child;
    // --map-file: the example uploads the room itself as well (Client::put_map_file).
    child.argv = {loop_binary(),
                  "--server",
                  address_,
                  "--map",
                  "room",
                  "--map-file",
                  (dir_ / "room.yaml").string(),
                  "--seconds",
                  std::to_string(seconds),
                  "--seed",
                  "3"};
    child.output_file = dir_ / "loop.out";
    Result<std::unique_ptr<ChildProcess>> process = ChildProcess::spawn(child);
    ASSERT_TRUE(process.ok()) << process.error();
    loop_ = std::move(process).value();
  }

  std::vector<Line> finish_loop() {
    const auto exit = loop_->wait_for_exit(std::chrono::seconds(120));
    EXPECT_TRUE(exit && exit->exited && exit->code == 0) << loop_->output();
    return parse(loop_->output());
  }

  fs::path dir_;
  std::string address_;
  int starts_ = 0;
  std::unique_ptr<ServerProcess> server_;
  std::unique_ptr<ChildProcess> loop_;
};

TEST_F(RobotLoop, PoseAtControlRateBetweenVerifiedEstimates) {
  const double seconds = 15.0;
  start_loop(seconds);
  const std::vector<Line> lines = finish_loop();

  size_t pose_at = 0, localized = 0, growths = 0, resets = 0;
  std::vector<size_t> controls_between_estimates;
  size_t controls_since_estimate = 0;
  bool seen_estimate = false;
  const Line* previous = nullptr;  // the previous pose_at line with a pose
  for (const Line& line : lines) {
    if (line.kind == "estimate") {
      if (seen_estimate) controls_between_estimates.push_back(controls_since_estimate);
      seen_estimate = true;
      controls_since_estimate = 0;
      if (line.fields.at(2) == "localized") {
        ++localized;
        expect_near_truth(line, 3, 7);
      }
      continue;
    }
    if (line.kind != "pose_at") continue;
    ++pose_at;
    ++controls_since_estimate;
    if (line.fields.at(1) == "none") continue;
    // pose_at <t> <x> <y> <theta> age <age_s> of <seq> truth <x> <y> <theta>
    const double age = std::stod(line.fields.at(5));
    EXPECT_GE(age, 0.0);
    // Dead reckoning from a fix at most a few scans old stays near the truth.
    if (age < 0.5) expect_near_truth(line, 1, 9);
    if (previous != nullptr) {
      const double previous_age = std::stod(previous->fields.at(5));
      const bool same_fix = previous->fields.at(7) == line.fields.at(7);
      if (same_fix) {
        EXPECT_GE(age, previous_age)
            << "age_s fell without a new verified pose at " << line.fields[0];
        growths += age > previous_age;
      } else {
        EXPECT_GT(std::stoull(line.fields.at(7)), std::stoull(previous->fields.at(7)));
        resets += age < previous_age;
      }
    }
    previous = &line;
  }
  // 50 Hz for `seconds`; the loop sleeps to absolute deadlines, so load delays a
  // cycle but does not drop it.
  EXPECT_GE(static_cast<double>(pose_at), 0.9 * 50.0 * seconds);
  EXPECT_GT(localized, 0u) << "no verified pose in " << seconds << " s";
  ASSERT_FALSE(controls_between_estimates.empty());
  std::sort(controls_between_estimates.begin(), controls_between_estimates.end());
  // 50 Hz control / 6.25 Hz scans = 8 poses per estimate.
  EXPECT_GE(controls_between_estimates[controls_between_estimates.size() / 2], 6u);
  EXPECT_GT(growths, 0u) << "age_s never grew between verified estimates";
  EXPECT_GT(resets, 0u) << "age_s never reset on a new verified estimate";
}

TEST_F(RobotLoop, SurvivesAServerRestartWithANewSession) {
  start_loop(40.0);
  ASSERT_TRUE(loop_->wait_for_line("localized", std::chrono::seconds(30))) << loop_->output();
  server_->process().kill_and_wait();
  std::this_thread::sleep_for(std::chrono::seconds(2));
  start_server();
  const std::vector<Line> lines = finish_loop();

  size_t sessions = 0, localized_after_restart = 0;
  bool reconnecting = false, failed_not_found = false;
  double max_age_before_new_session = 0.0;
  for (const Line& line : lines) {
    if (line.kind == "session") ++sessions;
    if (line.kind == "state" && !line.fields.empty()) {
      reconnecting = reconnecting || line.fields[0] == "reconnecting";
      failed_not_found =
          failed_not_found ||
          (line.fields[0] == "failed" && line.fields.size() > 1 && line.fields[1] == "NOT_FOUND:");
    }
    if (line.kind == "pose_at" && sessions == 1 && line.fields.at(1) != "none") {
      max_age_before_new_session = std::max(max_age_before_new_session, std::stod(line.fields[5]));
    }
    if (line.kind == "estimate" && sessions == 2 && line.fields.at(2) == "localized") {
      ++localized_after_restart;
      expect_near_truth(line, 3, 7);
    }
  }
  EXPECT_TRUE(reconnecting) << "the loop never saw the stream break";
  EXPECT_TRUE(failed_not_found) << "the restarted server should have forgotten the session";
  EXPECT_EQ(sessions, 2u) << "one session before the restart, one after";
  EXPECT_GT(localized_after_restart, 0u) << "no verified pose after the restart";
  // The server was away for 2 s: pose_at kept dead reckoning with a growing age.
  EXPECT_GT(max_age_before_new_session, 1.0);
}

TEST_F(RobotLoop, RefusesANonPositiveDuration) {
  ChildOptions child;
  child.argv = {loop_binary(), "--server", address_, "--map", "room", "--seconds", "0"};
  child.output_file = dir_ / "refused.out";
  Result<std::unique_ptr<ChildProcess>> process = ChildProcess::spawn(child);
  ASSERT_TRUE(process.ok()) << process.error();
  const auto exit = (*process)->wait_for_exit(std::chrono::seconds(30));
  ASSERT_TRUE(exit.has_value());
  EXPECT_TRUE(exit->exited && exit->code == 2) << exit->to_string();
  EXPECT_NE((*process)->output().find("--seconds"), std::string::npos) << (*process)->output();
}

}  // namespace
}  // namespace psoloc
