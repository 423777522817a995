// The README's "Using it" block run as pasted into a script: simulate, localize
// offline, then `psoloc-server ... &` followed at once by the network commands. The
// commands start before the server listens; they must wait for it (wait-for-ready),
// not fail with UNAVAILABLE. Only the port (tests never bind a fixed one) and HOME
// (where the example's --data-dir lives) are changed.

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/server/process/server_process.h"
#include "tests/server/server_test_support.h"

namespace psoloc {
namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The first ```sh block after `heading`.
std::string sh_block_after(const std::string& markdown, const std::string& heading) {
  const size_t at = markdown.find(heading);
  if (at == std::string::npos) return "";
  const size_t open = markdown.find("```sh\n", at);
  if (open == std::string::npos) return "";
  const size_t body = open + 6;
  const size_t close = markdown.find("```", body);
  return close == std::string::npos ? "" : markdown.substr(body, close - body);
}

void replace_all(std::string& text, const std::string& from, const std::string& to) {
  for (size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) {
    text.replace(at, from.size(), to);
  }
}

// A loopback port that was free a moment ago.
int free_port() {
  PsolocServer probe;
  ServerOptions options;
  options.listen = "127.0.0.1:0";
  Result<int> port = probe.start(options);
  return port.ok() ? *port : 0;
}

TEST(ReadmeExamples, UsingItBlockRunsAsAScript) {
  std::string block = sh_block_after(read_text(testing::source_dir() / "README.md"), "## Using it");
  ASSERT_NE(block.find("psoloc-server"), std::string::npos) << "no server example in:\n" << block;
  ASSERT_NE(block.find("&\n"), std::string::npos) << "the server is not started in the background";
  const int port = free_port();
  ASSERT_GT(port, 0);
  const std::string default_address = "127.0.0.1:" + std::to_string(kDefaultServerPort);
  ASSERT_NE(block.find(default_address), std::string::npos) << block;
  replace_all(block, default_address, "127.0.0.1:" + std::to_string(port));

  const fs::path dir = testing::make_temp_dir("readme");
  const fs::path bin = testing::built_binary("bin");
  const std::string script = "set -e\nexport PATH='" + bin.string() + "':\"$PATH\"\nexport HOME='" +
                             dir.string() + "'\ncd \"$HOME\"\n" +
                             "trap 'kill $(jobs -p) 2>/dev/null || true; wait' EXIT\n" + block;
  testing::ChildOptions child;
  child.argv = {"/bin/bash", "-c", script};
  child.output_file = dir / "output.log";
  Result<std::unique_ptr<testing::ChildProcess>> process = testing::ChildProcess::spawn(child);
  ASSERT_TRUE(process.ok()) << process.error();
  const std::optional<testing::ExitStatus> exit =
      (*process)->wait_for_exit(std::chrono::seconds(240));
  const std::string output = (*process)->output();
  ASSERT_TRUE(exit.has_value()) << "the block did not finish; output:\n" << output;
  EXPECT_TRUE(exit->exited && exit->code == 0) << exit->to_string() << "\nscript:\n"
                                               << script << "\noutput:\n"
                                               << output;
  EXPECT_EQ(output.find("UNAVAILABLE"), std::string::npos) << output;
  EXPECT_GT(fs::file_size(dir / "traj.tum"), 0u);
}

}  // namespace
}  // namespace psoloc
