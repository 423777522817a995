// `psoloc-lab bench latency` and `bench load` through their command lines, against the
// in-process server they start: the CSVs they write add up (no timing assertions).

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

#include "tools/lab/commands/bench_group.h"
#include "tools/psoloc/run/command_error.h"

namespace psoloc {
namespace {

std::vector<std::map<std::string, std::string>> read_csv(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::string line;
  std::vector<std::string> header;
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    std::vector<std::string> fields;
    std::stringstream split(line);
    for (std::string f; std::getline(split, f, ',');) fields.push_back(f);
    if (header.empty()) {
      header = fields;
      continue;
    }
    std::map<std::string, std::string> row;
    for (size_t i = 0; i < header.size() && i < fields.size(); ++i) row[header[i]] = fields[i];
    rows.push_back(row);
  }
  return rows;
}

void run_psoloc(std::vector<std::string> args) {
  CLI::App app;
  app.require_subcommand(1);
  add_bench_command(app);
  std::reverse(args.begin(), args.end());  // CLI11 takes the arguments reversed
  app.parse(args);
}

std::filesystem::path temp_path(const std::string& name) {
  return std::filesystem::temp_directory_path() /
         ("psoloc-bench-net-" + std::to_string(::getpid()) + "-" + name);
}

TEST(BenchNet, LoadWritesOneRowWhoseCountsAddUp) {
  const auto csv = temp_path("load.csv");
  ASSERT_NO_THROW(run_psoloc({"bench", "load", "--sessions", "3", "--duration", "2", "--warmup",
                              "0", "--threads", "2", "--out", csv.string()}));
  const auto rows = read_csv(csv);
  ASSERT_EQ(rows.size(), 1U);
  const auto& r = rows[0];
  EXPECT_EQ(r.at("sessions"), "3");
  EXPECT_EQ(r.at("sent"), "36");
  EXPECT_EQ(std::stoull(r.at("answered")) + std::stoull(r.at("dropped")) +
                std::stoull(r.at("sdk_coalesced")),
            36U);
  EXPECT_EQ(r.at("lost"), "0");
  EXPECT_EQ(r.at("errors"), "0");
  EXPECT_EQ(r.at("counter_mismatches"), "0");
  std::filesystem::remove(csv);
}

TEST(BenchNet, LatencyTimesEveryScanOnBothPaths) {
  const auto csv = temp_path("latency.csv");
  ASSERT_NO_THROW(run_psoloc({"bench", "latency", "--scans", "8", "--seed", "3", "--threads", "2",
                              "--out", csv.string()}));
  const auto rows = read_csv(csv);
  ASSERT_EQ(rows.size(), 8U);
  for (const auto& row : rows) {
    EXPECT_GT(std::stod(row.at("latency_ms")), 0.0);
    EXPECT_GT(std::stod(row.at("offline_ms")), 0.0);
    EXPECT_EQ(row.at("same_as_offline"), "1");
  }
  std::filesystem::remove(csv);
}

TEST(BenchNet, AnUnreachableServerIsAnErrorNamingIt) {
  // Nothing listens on port 1: uploading the bench map fails, naming the address.
  try {
    run_psoloc({"bench", "soak", "--server", "127.0.0.1:1", "--timeout", "2", "--duration", "1",
                "--server-pid", "1"});
    ADD_FAILURE() << "expected a CommandError";
  } catch (const CommandError& e) {
    EXPECT_NE(std::string(e.what()).find("127.0.0.1:1"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace psoloc
