// `psoloc map build` end to end on the GMapping-corrected Intel log: the grid it
// writes is in the log's (gfs) frame, so the reference poses fall on free cells.

#include <gtest/gtest.h>
#include <CLI/CLI.hpp>

#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "core/eval/trajectory_eval.h"
#include "core/io/map_file.h"
#include "core/map/search_space.h"
#include "tests/support/shared_data.h"
#include "tools/psoloc/commands/commands.h"
#include "tools/psoloc/run/command_error.h"

namespace psoloc {
namespace {

void run_cli(std::vector<std::string> args) {
  CLI::App app{"psoloc"};
  add_map_build_command(app);
  add_eval_command(app);
  std::vector<const char*> argv{"psoloc"};
  for (const std::string& a : args) argv.push_back(a.c_str());
  app.parse(static_cast<int>(argv.size()), argv.data());
}

TEST(MapBuildCommand, IntelGridAgreesWithTheReferencePoses) {
  PSOLOC_REQUIRE_SHARED_FILE("data/stachniss_gfs_corrected/intel-corrected.log.gz");
  PSOLOC_REQUIRE_SHARED_FILE("data/reference_poses/intel.gfs_reference.txt");
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("psoloc_map_build_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string out = (dir / "intel.yaml").string();
  run_cli({"map", "build", "--log",
           ::psoloc::testing::shared_file("data/stachniss_gfs_corrected/intel-corrected.log.gz"),
           "--resolution", "0.05", "--out", out});
  Result<Map> map = load_map(out);
  ASSERT_TRUE(map.ok()) << map.error();
  ASSERT_TRUE(std::holds_alternative<OccupancyGrid>(*map));
  const OccupancyGrid& grid = std::get<OccupancyGrid>(*map);
  EXPECT_DOUBLE_EQ(grid.resolution_m, 0.05);

  Result<Trajectory> reference = read_reference_poses(
      ::psoloc::testing::shared_file("data/reference_poses/intel.gfs_reference.txt"));
  ASSERT_TRUE(reference.ok()) << reference.error();
  size_t free = 0;
  for (const StampedPose& p : *reference) {
    int col = 0, row = 0;
    if (grid.world_to_cell(p.pose.translation(), &col, &row) && grid.is_free(col, row)) ++free;
  }
  EXPECT_GE(free, reference->size() * 99 / 100) << free << " of " << reference->size();
  std::filesystem::remove_all(dir);
}

TEST(MapBuildCommand, IntelWallMapHasTheFreeSpaceOfTheReferencePoses) {
  PSOLOC_REQUIRE_SHARED_FILE("data/stachniss_gfs_corrected/intel-corrected.log.gz");
  PSOLOC_REQUIRE_SHARED_FILE("data/reference_poses/intel.gfs_reference.txt");
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("psoloc_map_build_walls_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string log =
      ::psoloc::testing::shared_file("data/stachniss_gfs_corrected/intel-corrected.log.gz");
  const std::string out = (dir / "walls.yaml").string();
  run_cli({"map", "build", "--walls", "--log", log, "--out", out});
  Result<Map> map = load_map(out);
  ASSERT_TRUE(map.ok()) << map.error();
  ASSERT_TRUE(std::holds_alternative<WallMap>(*map));
  const auto space = make_search_space(*map);
  Result<Trajectory> reference = read_reference_poses(
      ::psoloc::testing::shared_file("data/reference_poses/intel.gfs_reference.txt"));
  ASSERT_TRUE(reference.ok()) << reference.error();
  size_t inside = 0;
  for (const StampedPose& p : *reference) inside += space->contains(p.pose.translation());
  EXPECT_GE(inside, reference->size() * 99 / 100) << inside << " of " << reference->size();

  // Only the long walls: refused with the reason, the map kept for inspection.
  const std::string sparse = (dir / "sparse.yaml").string();
  try {
    run_cli({"map", "build", "--walls", "--log", log, "--out", sparse, "--min-length", "2"});
    ADD_FAILURE() << "a map of the long walls only was not refused";
  } catch (const CommandError& e) {
    EXPECT_NE(std::string(e.what()).find("UNFIT for localization"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("not explained by the walls"), std::string::npos)
        << e.what();
  }
  EXPECT_TRUE(std::filesystem::exists(sparse));
  std::filesystem::remove_all(dir);
}

TEST(MapBuildCommand, JoinsAnExistingMapGroup) {
  CLI::App app{"psoloc"};
  CLI::App* map = app.add_subcommand("map", "existing group");
  add_map_build_command(app);
  EXPECT_NO_THROW(map->get_subcommand("build"));
}

}  // namespace
}  // namespace psoloc
