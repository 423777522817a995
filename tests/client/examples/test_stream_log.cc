// psoloc_stream_log, the SDK's example robot program, run as a user runs it against a
// real psoloc-server: a three-laser (Pepper) log is streamed as one scan per
// timestamp, not one per laser line, and at the log's pace.

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "tests/server/process/server_process.h"
#include "tests/server/server_test_support.h"

namespace psoloc {
namespace {

namespace fs = std::filesystem;
using testing::Ran;
using testing::ServerProcess;
using testing::succeeded;

Ran run(const std::vector<std::string>& argv, const fs::path& output) {
  return testing::run_to_exit(argv, output, std::chrono::seconds(180));
}

struct LogShape {
  size_t laser_lines = 0;
  std::vector<double> scan_timestamps;  // one per distinct consecutive timestamp
};

// The log's laser lines and the timestamps of its scans, read independently of the
// example (the timestamp is the third-last field of a ROBOTLASER1 line).
LogShape read_shape(const fs::path& log) {
  LogShape shape;
  std::ifstream in(log);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("ROBOTLASER1 ", 0) != 0) continue;
    std::istringstream fields(line);
    std::vector<std::string> tokens;
    for (std::string token; fields >> token;) tokens.push_back(token);
    const double timestamp = std::stod(tokens.at(tokens.size() - 3));
    ++shape.laser_lines;
    if (shape.scan_timestamps.empty() || shape.scan_timestamps.back() != timestamp) {
      shape.scan_timestamps.push_back(timestamp);
    }
  }
  return shape;
}

class StreamLog : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing::make_temp_dir("stream_log");
    const Ran sim = run({testing::built_binary("bin/psoloc").string(), "simulate", "--out",
                         (dir_ / "robot.log").string(), "--map-out", (dir_ / "room.yaml").string(),
                         "--lasers", "pepper", "--seed", "5"},
                        dir_ / "simulate.out");
    ASSERT_TRUE(succeeded(sim)) << sim.output;
    Result<std::unique_ptr<ServerProcess>> server = ServerProcess::start({}, dir_ / "server.log");
    ASSERT_TRUE(server.ok()) << server.error();
    server_ = std::move(server).value();
    const Ran put = run({testing::built_binary("bin/psoloc").string(), "map", "put", "--server",
                         server_->address(), "room", (dir_ / "room.yaml").string()},
                        dir_ / "put.out");
    ASSERT_TRUE(succeeded(put)) << put.output;
  }
  void TearDown() override { fs::remove_all(dir_); }

  Ran stream(const std::string& rate) {
    return run(
        {testing::built_binary("client/psoloc_stream_log").string(), "--server", server_->address(),
         "--map", "room", "--log", (dir_ / "robot.log").string(), "--rate", rate},
        dir_ / ("stream_" + rate + ".out"));
  }

  fs::path dir_;
  std::unique_ptr<ServerProcess> server_;
};

TEST_F(StreamLog, SendsOneScanPerTimestampWithAllItsLasers) {
  const LogShape shape = read_shape(dir_ / "robot.log");
  ASSERT_GT(shape.scan_timestamps.size(), 2u);
  ASSERT_EQ(shape.laser_lines, 3 * shape.scan_timestamps.size()) << "Pepper has three lasers";
  const Ran ran = stream("0");
  ASSERT_TRUE(succeeded(ran)) << ran.output;
  EXPECT_NE(ran.output.find("read " + std::to_string(shape.scan_timestamps.size()) + " scans"),
            std::string::npos)
      << ran.output;
  // Every estimate line carries the timestamp of a scan of the log.
  std::istringstream lines(ran.output);
  std::set<double> estimated;
  const std::set<std::string> known_statuses = {"need_more_data", "localized", "unverified", "lost",
                                                "ambiguous"};
  for (std::string line; std::getline(lines, line);) {
    std::istringstream fields(line);
    unsigned long long sequence = 0;
    double timestamp = 0.0;
    std::string status;
    if (!(fields >> sequence >> timestamp >> status)) continue;
    if (!known_statuses.count(status)) continue;
    estimated.insert(timestamp);
  }
  ASSERT_FALSE(estimated.empty()) << ran.output;
  EXPECT_LE(estimated.size(), shape.scan_timestamps.size());
  for (const double t : estimated) {
    bool found = false;
    for (const double s : shape.scan_timestamps) found = found || std::abs(s - t) < 1e-3;
    EXPECT_TRUE(found) << "estimate at " << t << " matches no scan of the log";
  }
}

TEST_F(StreamLog, PacesAtTheLogsRate) {
  const LogShape shape = read_shape(dir_ / "robot.log");
  ASSERT_GT(shape.scan_timestamps.size(), 2u);
  const double log_seconds = shape.scan_timestamps.back() - shape.scan_timestamps.front();
  const double rate = 4.0;
  const auto start = std::chrono::steady_clock::now();
  const Ran ran = stream("4");
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_TRUE(succeeded(ran)) << ran.output;
  // A lower bound only: sleeping until each scan's time can be late, never early.
  EXPECT_GE(elapsed, log_seconds / rate) << "log " << log_seconds << " s at x" << rate;
}

TEST_F(StreamLog, RefusesANegativeRate) {
  const Ran ran = stream("-1");
  EXPECT_FALSE(succeeded(ran));
  EXPECT_NE(ran.output.find("--rate"), std::string::npos) << ran.output;
}

}  // namespace
}  // namespace psoloc
