// `psoloc localize` through its command line: offline, and with --server through
// a session on an in-process server. Both write the same trajectory for the same
// log, config and seed.

#include <gtest/gtest.h>
#include <CLI/CLI.hpp>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "server/psoloc_server.h"
#include "tools/psoloc/commands/commands.h"
#include "tools/psoloc/run/command_error.h"

namespace psoloc {
namespace {

void run_cli(const std::vector<std::string>& args) {
  CLI::App app{"psoloc"};
  add_localize_command(app);
  add_simulate_command(app);
  add_map_command(app);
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

// The report with its compute_ms column (the 11th) blanked.
std::string without_compute_ms(const std::string& csv) {
  std::stringstream in(csv);
  std::string out;
  for (std::string line; std::getline(in, line);) {
    std::stringstream fields(line);
    int column = 0;
    for (std::string field; std::getline(fields, field, ','); ++column) {
      out += (column == 10 ? std::string("-") : field) + ",";
    }
    out += "\n";
  }
  return out;
}

class LocalizeCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("psoloc_localize_cmd_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
    run_cli({"simulate", "--out", path("robot.log"), "--map-out", path("room.yaml"), "--seed", "5",
             "--pcl", "1", "--steps-between", "1"});
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  // Starts `server` on a free loopback port with the simulated room uploaded as
  // "room"; its address, or "" when it did not start.
  std::string start_with_room(PsolocServer& server) {
    ServerOptions options;
    options.listen = "127.0.0.1:0";
    options.threads = 2;
    if (!server.start(options).ok()) return "";
    run_cli({"map", "put", "--server", server.address(), "room", path("room.yaml")});
    return server.address();
  }

  std::filesystem::path dir_;
};

TEST_F(LocalizeCommandTest, WithServerWritesTheSameTrajectoryAsOffline) {
  PsolocServer server;
  const std::string address = start_with_room(server);
  ASSERT_FALSE(address.empty());

  run_cli({"localize", "--map", path("room.yaml"), "--log", path("robot.log"), "--seed", "9",
           "--out", path("offline.tum"), "--report", path("offline.csv")});
  run_cli({"localize", "--server", address, "--map", "room", "--log", path("robot.log"), "--seed",
           "9", "--out", path("remote.tum"), "--report", path("remote.csv")});

  const std::string offline = read_text(path("offline.tum"));
  EXPECT_FALSE(offline.empty());
  EXPECT_EQ(read_text(path("remote.tum")), offline);
  // Every report column but compute_ms (measured on each side) is equal too.
  EXPECT_EQ(without_compute_ms(read_text(path("remote.csv"))),
            without_compute_ms(read_text(path("offline.csv"))));
  // And the hypotheses beside the reports: poses, shares, evidence and covariances.
  const std::string hypotheses = read_text(path("offline.hypotheses.csv"));
  EXPECT_NE(hypotheses.find('\n'), std::string::npos);
  EXPECT_EQ(read_text(path("remote.hypotheses.csv")), hypotheses);
  server.shutdown();
}

// Issue 11: the old wire dropped legal zeros ("0 means unset"), so a config with
// zeros ran differently on a server. Zeros that change the run, and a degree value.
TEST_F(LocalizeCommandTest, ConfigWithZerosGivesTheSamePosesOnTheServer) {
  PsolocServer server;
  const std::string address = start_with_room(server);
  ASSERT_FALSE(address.empty());
  {
    std::ofstream config(path("zeros.yaml"));
    // A gbest swarm without inertia (social takes over from the ring's pull).
    config << "optimizer:\n  pso:\n    neighborhood: 0\n    inertia: 0\n    social: 1.5\n"
              "alm:\n  max_repeats: 0\n  pair_fitness_gate_m: 0\n  max_rotation_error_deg: 12\n";
  }
  run_cli({"localize", "--map", path("room.yaml"), "--log", path("robot.log"), "--config",
           path("zeros.yaml"), "--out", path("offline.tum"), "--report", path("offline.csv")});
  run_cli({"localize", "--server", address, "--map", "room", "--log", path("robot.log"), "--config",
           path("zeros.yaml"), "--out", path("remote.tum"), "--report", path("remote.csv")});
  // The zeros matter: the default preset's run differs.
  run_cli({"localize", "--map", path("room.yaml"), "--log", path("robot.log"), "--out",
           path("default.tum")});

  const std::string offline = read_text(path("offline.tum"));
  EXPECT_FALSE(offline.empty());
  EXPECT_EQ(read_text(path("remote.tum")), offline);
  EXPECT_EQ(without_compute_ms(read_text(path("remote.csv"))),
            without_compute_ms(read_text(path("offline.csv"))));
  EXPECT_NE(read_text(path("default.tum")), offline);
  server.shutdown();
}

TEST_F(LocalizeCommandTest, ServerOnlyFlagsNeedServer) {
  EXPECT_THROW(run_cli({"localize", "--map", path("room.yaml"), "--log", path("robot.log"),
                        "--rate", "1.0"}),
               CLI::ParseError);
  EXPECT_THROW(run_cli({"localize", "--map", path("room.yaml"), "--log", path("robot.log"),
                        "--keep-session"}),
               CLI::ParseError);
}

TEST_F(LocalizeCommandTest, OfflineMissingMapFileIsRefusedNamingTheFlag) {
  try {
    run_cli({"localize", "--map", path("nowhere.yaml"), "--log", path("robot.log")});
    FAIL() << "a missing map file was accepted";
  } catch (const CommandError& e) {
    EXPECT_NE(std::string(e.what()).find("--map"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("nowhere.yaml"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace psoloc
