// psoloc-server refusing addresses it cannot serve, as a user meets it: a second
// server on a port already taken (gRPC's SO_REUSEPORT would let both serve, with
// requests alternating between them at random), and a port out of range.

#include <gtest/gtest.h>

#include <chrono>
#include <string>

#include "tests/server/process/server_process.h"
#include "tests/server/server_test_support.h"

namespace psoloc {
namespace {

using testing::ChildOptions;
using testing::ChildProcess;
using testing::ServerProcess;

// Runs psoloc-server with `flags`; it must exit by itself within 30 s.
testing::ExitStatus run_server_to_exit(const std::vector<std::string>& flags,
                                       const std::filesystem::path& output, std::string* text) {
  ChildOptions child;
  child.argv = {testing::server_binary().string()};
  child.argv.insert(child.argv.end(), flags.begin(), flags.end());
  child.output_file = output;
  Result<std::unique_ptr<ChildProcess>> process = ChildProcess::spawn(child);
  EXPECT_TRUE(process.ok()) << (process.ok() ? "" : process.error());
  if (!process.ok()) return {};
  std::optional<testing::ExitStatus> exit = (*process)->wait_for_exit(std::chrono::seconds(30));
  *text = (*process)->output();
  EXPECT_TRUE(exit.has_value()) << "still running; output:\n" << *text;
  return exit.value_or(testing::ExitStatus{});
}

TEST(ServerListen, SecondServerOnATakenPortIsRefusedNamingIt) {
  const std::filesystem::path dir = testing::make_temp_dir("listen");
  Result<std::unique_ptr<ServerProcess>> first = ServerProcess::start({}, dir / "first.log");
  ASSERT_TRUE(first.ok()) << first.error();
  const std::string address = (*first)->address();

  std::string output;
  const testing::ExitStatus second =
      run_server_to_exit({"--listen", address}, dir / "second.log", &output);
  EXPECT_TRUE(second.exited && second.code != 0) << second.to_string() << "\n" << output;
  EXPECT_NE(output.find("cannot listen on " + address), std::string::npos) << output;
  EXPECT_NE(output.find("in use"), std::string::npos) << output;
  EXPECT_TRUE((*first)->process().running());  // the first one keeps serving
}

TEST(ServerListen, PortOutOfRangeIsRefused) {
  const std::filesystem::path dir = testing::make_temp_dir("listen");
  std::string output;
  const testing::ExitStatus exit =
      run_server_to_exit({"--listen", "127.0.0.1:99999"}, dir / "server.log", &output);
  EXPECT_TRUE(exit.exited && exit.code != 0) << exit.to_string() << "\n" << output;
  EXPECT_NE(output.find("--listen: port '99999' of '127.0.0.1:99999' is out of range 0-65535"),
            std::string::npos)
      << output;
  const testing::ExitStatus http = run_server_to_exit(
      {"--listen", "127.0.0.1:0", "--http", "127.0.0.1:70000"}, dir / "http.log", &output);
  EXPECT_TRUE(http.exited && http.code != 0) << http.to_string() << "\n" << output;
  EXPECT_NE(output.find("--http: port '70000'"), std::string::npos) << output;
}

}  // namespace
}  // namespace psoloc
