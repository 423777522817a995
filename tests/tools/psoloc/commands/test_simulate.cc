// `psoloc simulate --world`: the world's path (or --random-path SEED), its map and the
// truth as TUM.

#include <gtest/gtest.h>
#include <CLI/CLI.hpp>

#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "core/eval/trajectory_eval.h"
#include "core/io/carmen_log.h"
#include "core/io/map_file.h"
#include "core/sim/random_path.h"
#include "core/sim/worlds/worlds.h"
#include "tests/support/pose_matchers.h"
#include "tools/psoloc/commands/commands.h"
#include "tools/psoloc/run/command_error.h"

namespace psoloc {
namespace {

using ::psoloc::testing::PoseNear;

void run_cli(const std::vector<std::string>& args) {
  CLI::App app{"psoloc"};
  add_simulate_command(app);
  std::vector<const char*> argv{"psoloc", "simulate"};
  for (const std::string& a : args) argv.push_back(a.c_str());
  app.parse(static_cast<int>(argv.size()), argv.data());
}

class SimulateCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        std::filesystem::temp_directory_path() / ("psoloc_simulate_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  std::filesystem::path dir_;
};

TEST_F(SimulateCommand, WorldWritesItsPathMapAndTruth) {
  run_cli({"--world", "office", "--lasers", "single270", "--pcl", "1", "--odom-slip", "--out",
           path("office.log"), "--map-out", path("office.yaml"), "--truth-out", path("truth.tum")});
  const World world = office_world();
  const std::vector<Pose2> steps = world_path_steps(world);

  Result<CarmenLog> log = read_carmen_log(path("office.log"));
  ASSERT_TRUE(log.ok()) << log.error();
  ASSERT_EQ(log->scans.size(), steps.size());
  Result<Trajectory> truth = read_tum_trajectory(path("truth.tum"));
  ASSERT_TRUE(truth.ok()) << truth.error();
  ASSERT_EQ(truth->size(), steps.size());
  for (size_t i = 0; i < steps.size(); ++i) {
    ASSERT_TRUE(log->scans[i].true_pose.has_value());
    EXPECT_THAT(log->scans[i].true_pose.value(), PoseNear(steps[i], 1e-6, 1e-6));
    EXPECT_NEAR((*truth)[i].timestamp_s, log->scans[i].timestamp_s, 1e-6);
    EXPECT_THAT((*truth)[i].pose, PoseNear(steps[i], 1e-6, 1e-6));
  }
  Result<Map> map = load_map(path("office.yaml"));
  ASSERT_TRUE(map.ok()) << map.error();
  ASSERT_TRUE(std::holds_alternative<WallMap>(*map));
  EXPECT_EQ(std::get<WallMap>(*map).walls().size(), world.map.walls().size());
}

// --random-path SEED drives random_waypoints(world, SEED) through the world: the
// log's truth is that path's steps, and the seed alone (not --seed) picks it.
TEST_F(SimulateCommand, RandomPathDrivesTheSeedsPath) {
  run_cli({"--world", "shelf_aisles", "--random-path", "42", "--seed", "3", "--out", path("a.log"),
           "--truth-out", path("a.tum")});
  run_cli(
      {"--world", "shelf_aisles", "--random-path", "42", "--seed", "4", "--out", path("b.log")});
  run_cli(
      {"--world", "shelf_aisles", "--random-path", "43", "--seed", "3", "--out", path("c.log")});
  const Result<World> world = with_random_path(shelf_aisles_world(), 42);
  ASSERT_TRUE(world.ok()) << world.error();
  const std::vector<Pose2> steps = world_path_steps(*world);
  Result<CarmenLog> a = read_carmen_log(path("a.log"));
  Result<CarmenLog> b = read_carmen_log(path("b.log"));
  Result<CarmenLog> c = read_carmen_log(path("c.log"));
  ASSERT_TRUE(a.ok() && b.ok() && c.ok());
  ASSERT_EQ(a->scans.size(), steps.size());
  ASSERT_EQ(b->scans.size(), steps.size());
  for (size_t i = 0; i < steps.size(); ++i) {
    EXPECT_THAT(a->scans[i].true_pose.value(), PoseNear(steps[i], 1e-6, 1e-6));
    EXPECT_THAT(b->scans[i].true_pose.value(), PoseNear(steps[i], 1e-6, 1e-6));
  }
  EXPECT_GT((c->scans.front().true_pose->translation() - steps.front().translation()).norm(), 1e-3);
  // The hand path is something else again.
  EXPECT_GT(
      (steps.front().translation() - shelf_aisles_world().waypoints.front().translation()).norm(),
      1e-3);
}

TEST_F(SimulateCommand, RandomPathNeedsAWorld) {
  EXPECT_THROW(run_cli({"--random-path", "1", "--out", path("x.log")}), CLI::RequiresError);
  EXPECT_FALSE(std::filesystem::exists(path("x.log")));
}

TEST_F(SimulateCommand, UnknownWorldNamesTheKnownOnes) {
  try {
    run_cli({"--world", "atlantis", "--out", path("x.log")});
    FAIL() << "an unknown world was accepted";
  } catch (const CommandError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("--world"), std::string::npos) << message;
    for (const std::string& name : world_names()) {
      EXPECT_NE(message.find(name), std::string::npos) << message;
    }
  }
  EXPECT_FALSE(std::filesystem::exists(path("x.log")));
}

TEST_F(SimulateCommand, WorldAndPosesExcludeEachOther) {
  const std::string poses = path("poses.txt");
  std::FILE* f = std::fopen(poses.c_str(), "w");
  ASSERT_NE(f, nullptr);
  std::fputs("1 1 0\n2 1 0\n", f);
  std::fclose(f);
  EXPECT_THROW(run_cli({"--world", "office", "--poses", poses, "--out", path("x.log")}),
               CLI::ExcludesError);
}

}  // namespace
}  // namespace psoloc
