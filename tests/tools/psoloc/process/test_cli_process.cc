// psoloc, psoloc-server and psoloc-lab as a new user meets them (issue 12, rough
// edges): --version, the server's start and close lines, one-line refusals of bad
// input (seed, TLS files, logs), eval on a TUM reference, --per-scan lines as the
// estimates arrive, the progress bar on a terminal only, Ctrl-C on a remote run,
// and `map rm` naming the sessions that block it.

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "psoloc/build_info.h"
#include "tests/server/process/server_process.h"
#include "tests/server/server_test_support.h"

namespace psoloc {
namespace {

namespace fs = std::filesystem;
using testing::ChildOptions;
using testing::ChildProcess;
using testing::ExitStatus;
using testing::ServerProcess;

std::string psoloc_binary() { return testing::built_binary("bin/psoloc").string(); }

using testing::Ran;
using testing::succeeded;

Ran run(const std::vector<std::string>& argv, const fs::path& output,
        std::chrono::seconds timeout = std::chrono::seconds(120)) {
  return testing::run_to_exit(argv, output, timeout);
}

class CliProcess : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = testing::make_temp_dir("cli"); }
  void TearDown() override { fs::remove_all(dir_); }

  // A simulated robot and its map (and the ground truth as TUM).
  void simulate() {
    const Ran sim = run({psoloc_binary(), "simulate", "--out", (dir_ / "robot.log").string(),
                         "--map-out", (dir_ / "room.yaml").string(), "--truth-out",
                         (dir_ / "truth.tum").string(), "--seed", "3", "--steps-between", "3"},
                        dir_ / "simulate.out");
    ASSERT_TRUE(succeeded(sim)) << sim.exit.to_string() << sim.output;
  }
  // A server with the simulated map uploaded as "room".
  void start_server_with_map(const std::vector<std::string>& flags = {}) {
    Result<std::unique_ptr<ServerProcess>> server =
        ServerProcess::start(flags, dir_ / "server.log");
    ASSERT_TRUE(server.ok()) << server.error();
    server_ = std::move(server).value();
    const Ran put = run({psoloc_binary(), "map", "put", "--server", server_->address(), "room",
                         (dir_ / "room.yaml").string()},
                        dir_ / "put.out");
    ASSERT_TRUE(succeeded(put)) << put.output;
  }

  fs::path dir_;
  std::unique_ptr<ServerProcess> server_;
};

TEST_F(CliProcess, VersionOfEveryProgramComesFromTheOneBuildInfo) {
  for (const std::string program : {"psoloc", "psoloc-server", "psoloc-lab"}) {
    const Ran ran = run({testing::built_binary("bin/" + program).string(), "--version"},
                        dir_ / (program + ".out"));
    EXPECT_TRUE(succeeded(ran)) << program << ": " << ran.output;
    EXPECT_EQ(ran.output, build_info::version_line(program) + "\n") << program;
    EXPECT_NE(ran.output.find(build_info::kVersion), std::string::npos);
  }
}

TEST_F(CliProcess, ServerLogsVersionDataDirAndHttpAtStart) {
  const fs::path data = dir_ / "maps";
  Result<std::unique_ptr<ServerProcess>> server = ServerProcess::start(
      {"--data-dir", data.string(), "--http", "127.0.0.1:0"}, dir_ / "server.log");
  ASSERT_TRUE(server.ok()) << server.error();
  const std::optional<std::string> line =
      (*server)->process().wait_for_line("data_dir=", std::chrono::seconds(10));
  ASSERT_TRUE(line.has_value()) << (*server)->process().output();
  EXPECT_NE(line->find(std::string("version ") + build_info::kVersion), std::string::npos) << *line;
  EXPECT_NE(line->find(build_info::kGitDescribe), std::string::npos) << *line;
  EXPECT_NE(line->find("data_dir=" + fs::absolute(data).lexically_normal().string()),
            std::string::npos)
      << *line;
  EXPECT_NE(line->find("http=127.0.0.1:"), std::string::npos) << *line;
}

TEST_F(CliProcess, BadSeedsAreRefusedNamingTheFlag) {
  for (const char* bad : {"-3", "18446744073709551616", "seven"}) {
    const Ran ran =
        run({psoloc_binary(), "simulate", "--out", (dir_ / "x.log").string(), "--seed", bad},
            dir_ / "seed.out");
    EXPECT_TRUE(ran.exit.exited && ran.exit.code != 0) << bad << ": " << ran.output;
    EXPECT_NE(ran.output.find("--seed"), std::string::npos) << ran.output;
    EXPECT_NE(ran.output.find(std::string("'") + bad + "'"), std::string::npos) << ran.output;
    EXPECT_FALSE(fs::exists(dir_ / "x.log")) << bad;
  }
}

TEST_F(CliProcess, TlsFilesWithoutPemAreOneLineNamingTheFile) {
  const fs::path not_pem = dir_ / "ca.txt";
  std::ofstream(not_pem) << "this is not a certificate\n";
  const Ran client =
      run({psoloc_binary(), "map", "ls", "--server", "127.0.0.1:1", "--tls-ca", not_pem.string()},
          dir_ / "client.out");
  EXPECT_TRUE(client.exit.exited && client.exit.code == 1) << client.output;
  EXPECT_EQ(client.output,
            "psoloc: --tls-ca: '" + not_pem.string() +
                "' holds no PEM certificate (no complete -----BEGIN CERTIFICATE----- "
                "block)\n");
  const Ran server = run({testing::server_binary().string(), "--listen", "127.0.0.1:0",
                          "--tls-cert", not_pem.string(), "--tls-key", not_pem.string()},
                         dir_ / "server.out", std::chrono::seconds(30));
  EXPECT_TRUE(server.exit.exited && server.exit.code != 0) << server.output;
  EXPECT_NE(server.output.find("--tls-cert: '" + not_pem.string() + "' holds no PEM certificate"),
            std::string::npos)
      << server.output;
}

TEST_F(CliProcess, EmptyOrNonCarmenLogIsAnErrorNamingTheFile) {
  simulate();
  const fs::path empty = dir_ / "empty.log";
  std::ofstream(empty).close();  // an empty file
  const Ran ran = run({psoloc_binary(), "localize", "--map", (dir_ / "room.yaml").string(), "--log",
                       empty.string()},
                      dir_ / "empty.out");
  EXPECT_TRUE(ran.exit.exited && ran.exit.code == 1) << ran.output;
  EXPECT_NE(ran.output.find(empty.string() + ": empty, expected a CARMEN log"), std::string::npos)
      << ran.output;
  const Ran tum = run({psoloc_binary(), "localize", "--map", (dir_ / "room.yaml").string(), "--log",
                       (dir_ / "truth.tum").string()},
                      dir_ / "tum.out");
  EXPECT_TRUE(tum.exit.exited && tum.exit.code == 1) << tum.output;
  EXPECT_NE(tum.output.find("truth.tum: no laser scans"), std::string::npos) << tum.output;
}

TEST_F(CliProcess, EvalAcceptsTheSimulatorsTumTruthAsReference) {
  simulate();
  const Ran localize =
      run({psoloc_binary(), "localize", "--map", (dir_ / "room.yaml").string(), "--log",
           (dir_ / "robot.log").string(), "--out", (dir_ / "traj.tum").string()},
          dir_ / "localize.out");
  ASSERT_TRUE(succeeded(localize)) << localize.output;
  const Ran eval = run({psoloc_binary(), "eval", "--traj", (dir_ / "traj.tum").string(),
                        "--reference", (dir_ / "truth.tum").string()},
                       dir_ / "eval.out");
  ASSERT_TRUE(succeeded(eval)) << eval.output;
  EXPECT_NE(eval.output.find("reference (TUM): "), std::string::npos) << eval.output;
  // The estimate is the localizer's verified poses against the truth: centimetres.
  const size_t at = eval.output.find("absolute: translation mean ");
  ASSERT_NE(at, std::string::npos) << eval.output;
  EXPECT_LT(std::stod(eval.output.substr(at + 27)), 0.15) << eval.output;
  // A log is neither TUM nor the reference-pose table.
  const Ran refused = run({psoloc_binary(), "eval", "--traj", (dir_ / "traj.tum").string(),
                           "--reference", (dir_ / "robot.log").string()},
                          dir_ / "refused.out");
  EXPECT_TRUE(refused.exit.exited && refused.exit.code == 1) << refused.output;
  EXPECT_NE(refused.output.find("expected TUM"), std::string::npos) << refused.output;
}

// Without a terminal, stderr gets no progress bar; on one (a pty through util-linux's
// `script`) it gets scans done, rate and ETA.
TEST_F(CliProcess, ProgressBarOnlyOnATerminal) {
  simulate();
  const std::vector<std::string> localize = {psoloc_binary(), "localize",
                                             "--map",         (dir_ / "room.yaml").string(),
                                             "--log",         (dir_ / "robot.log").string()};
  const Ran piped = run(localize, dir_ / "piped.out");
  ASSERT_TRUE(succeeded(piped)) << piped.output;
  EXPECT_EQ(piped.output.find("ETA"), std::string::npos) << piped.output;
  if (!fs::exists("/usr/bin/script")) GTEST_SKIP() << "no /usr/bin/script (util-linux) for a pty";
  std::string command;
  for (const std::string& word : localize) command += "'" + word + "' ";
  const Ran tty = run({"/usr/bin/script", "-qec", command, "/dev/null"}, dir_ / "tty.out");
  ASSERT_TRUE(succeeded(tty)) << tty.output;
  EXPECT_NE(tty.output.find("ETA"), std::string::npos) << tty.output;
  EXPECT_NE(tty.output.find("/s"), std::string::npos) << tty.output;
}

// --rate 1.0 replays at the log's pace (1 scan/s here): lines appear while it runs.
// Ctrl-C then writes what was received, closes the session (exit 130), and the
// server logs the session's summary.
TEST_F(CliProcess, PerScanStreamsAndCtrlCWritesWhatWasReceivedAndClosesTheSession) {
  simulate();
  start_server_with_map();
  ChildOptions child;
  child.argv = {psoloc_binary(),
                "localize",
                "--server",
                server_->address(),
                "--map",
                "room",
                "--log",
                (dir_ / "robot.log").string(),
                "--rate",
                "1.0",
                "--per-scan",
                "--out",
                (dir_ / "traj.tum").string(),
                "--all"};
  child.output_file = dir_ / "localize.out";
  Result<std::unique_ptr<ChildProcess>> localize = ChildProcess::spawn(child);
  ASSERT_TRUE(localize.ok()) << localize.error();
  // Scan 2's line, while the log has many more to go: printed as it arrived.
  ASSERT_TRUE((*localize)->wait_for_line("     2 ", std::chrono::seconds(30)).has_value())
      << (*localize)->output();
  EXPECT_TRUE((*localize)->running());
  ASSERT_TRUE((*localize)->send_signal(SIGINT));
  const std::optional<ExitStatus> exit = (*localize)->wait_for_exit(std::chrono::seconds(20));
  ASSERT_TRUE(exit.has_value()) << "Ctrl-C did not end the run:\n" << (*localize)->output();
  const std::string output = (*localize)->output();
  EXPECT_TRUE(exit->exited && exit->code == 130) << exit->to_string() << "\n" << output;
  EXPECT_NE(output.find("interrupted after "), std::string::npos) << output;
  EXPECT_NE(output.find("interrupted: closing session"), std::string::npos) << output;
  ASSERT_TRUE(fs::exists(dir_ / "traj.tum"));

  const Ran ls =
      run({psoloc_binary(), "session", "ls", "--server", server_->address()}, dir_ / "ls.out");
  EXPECT_TRUE(succeeded(ls)) << ls.output;
  EXPECT_NE(ls.output.find("no sessions"), std::string::npos) << ls.output;
  const std::optional<std::string> summary =
      server_->process().wait_for_line("event=close", std::chrono::seconds(10));
  ASSERT_TRUE(summary.has_value()) << server_->process().output();
  EXPECT_NE(summary->find("map=room preset=default scans="), std::string::npos) << *summary;
  EXPECT_NE(summary->find("latency_p99_ms="), std::string::npos) << *summary;
}

TEST_F(CliProcess, MapRmNamesTheSessionsThatBlockIt) {
  simulate();
  start_server_with_map();
  std::vector<std::string> ids;
  for (int i = 0; i < 2; ++i) {
    const Ran created =
        run({psoloc_binary(), "session", "create", "--server", server_->address(), "--map", "room"},
            dir_ / "create.out");
    ASSERT_TRUE(succeeded(created)) << created.output;
    ids.push_back(created.output.substr(0, created.output.find('\n')));
  }
  const Ran rm =
      run({psoloc_binary(), "map", "rm", "--server", server_->address(), "room"}, dir_ / "rm.out");
  EXPECT_TRUE(rm.exit.exited && rm.exit.code == 1) << rm.output;
  EXPECT_NE(rm.output.find("FAILED_PRECONDITION"), std::string::npos) << rm.output;
  for (const std::string& id : ids) EXPECT_NE(rm.output.find(id), std::string::npos) << rm.output;
}

}  // namespace
}  // namespace psoloc
