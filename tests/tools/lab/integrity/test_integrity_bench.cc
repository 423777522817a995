// `psoloc-lab bench integrity --random-paths`: each simulated run drives the random
// path of its own run seed, so a row's runs reproduce with `psoloc simulate
// --random-path S --seed S`; without the flag every run drives the hand path.

#include "tools/lab/integrity/integrity_bench.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/sim/random_path.h"
#include "core/sim/worlds/worlds.h"

namespace psoloc {
namespace {

std::vector<std::vector<std::string>> read_csv(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream fields(line);
    std::string cell;
    while (std::getline(fields, cell, ',')) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

class IntegrityBenchPaths : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("psoloc_integrity_paths_" + std::to_string(::getpid()));
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // The scans of every run of a quick bench on the paper room, by run seed.
  std::vector<std::pair<uint64_t, size_t>> run(bool random_paths, const std::string& name) {
    IntegrityBenchOptions options;
    options.quick = true;
    options.seeds = 2;
    options.worlds = {"paper_room"};
    options.real = false;
    options.random_paths = random_paths;
    options.seed = 5;
    options.out_dir = dir_ / name;
    options.progress = nullptr;
    const Result<IntegrityBenchSummary> summary = run_integrity_bench(options);
    EXPECT_TRUE(summary.ok()) << summary.error();
    const std::vector<std::vector<std::string>> rows =
        read_csv(options.out_dir / "integrity_runs.csv");
    EXPECT_GE(rows.size(), 2u);
    std::vector<std::pair<uint64_t, size_t>> runs;
    for (size_t i = 1; i < rows.size(); ++i) {
      EXPECT_EQ(rows[i][0], "paper_room");
      runs.emplace_back(std::stoull(rows[i][3]), std::stoul(rows[i][4]));
    }
    return runs;
  }

  std::filesystem::path dir_;
};

TEST_F(IntegrityBenchPaths, EachRunDrivesTheRandomPathOfItsSeed) {
  const std::vector<std::pair<uint64_t, size_t>> runs = run(true, "random");
  ASSERT_EQ(runs.size(), 8u);  // 2 sensors x 2 noise levels x 2 seeds
  bool differs = false;
  for (const auto& [seed, scans] : runs) {
    const Result<World> world = with_random_path(paper_room_world(), seed);
    ASSERT_TRUE(world.ok()) << world.error();
    EXPECT_EQ(scans, world_path_steps(*world).size()) << "run seed " << seed;
    differs |= scans != world_path_steps(paper_room_world()).size();
  }
  EXPECT_TRUE(differs) << "every random path has the hand path's scan count";
  const std::string report = read_text(dir_ / "random" / "report.md");
  EXPECT_NE(report.find("random paths"), std::string::npos);
  EXPECT_NE(report.find("--random-path S"), std::string::npos);
}

TEST_F(IntegrityBenchPaths, WithoutTheFlagEveryRunDrivesTheHandPath) {
  const size_t hand = world_path_steps(paper_room_world()).size();
  for (const auto& [seed, scans] : run(false, "hand")) {
    EXPECT_EQ(scans, hand) << "run seed " << seed;
  }
  EXPECT_EQ(read_text(dir_ / "hand" / "report.md").find("random path"), std::string::npos);
}

}  // namespace
}  // namespace psoloc
