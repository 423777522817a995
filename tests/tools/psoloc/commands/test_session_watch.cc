// `psoloc session watch` against an in-process server with a fake localizer.

#include <gtest/gtest.h>
#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "tests/server/server_test_support.h"
#include "tools/psoloc/commands/commands.h"
#include "tools/psoloc/run/command_error.h"

namespace psoloc {
namespace {

std::string run_watch(const std::vector<std::string>& args) {
  CLI::App app{"psoloc"};
  add_session_command(app);
  add_session_watch_command(app);
  std::vector<const char*> argv{"psoloc", "session", "watch"};
  for (const std::string& a : args) argv.push_back(a.c_str());
  ::testing::internal::CaptureStdout();
  try {
    app.parse(static_cast<int>(argv.size()), argv.data());
  } catch (...) {
    ::testing::internal::GetCapturedStdout();
    throw;
  }
  return ::testing::internal::GetCapturedStdout();
}

class SessionWatchTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ServerOptions options;
    options.localizer_factory = testing::fake_factory(log_);
    harness_ = std::make_unique<testing::ServerHarness>(options);
    ASSERT_TRUE(harness_->ok()) << harness_->error();
    ASSERT_TRUE(harness_->put_map(testing::room_map("room")).ok());
    id_ = harness_->create_session("room");
    // Three scans through a Localize stream, each answered.
    grpc::ClientContext context;
    auto stream = harness_->sessions().Localize(&context);
    v1::PoseEstimate estimate;
    for (uint64_t i = 1; i <= 3; ++i) {
      ASSERT_TRUE(stream->Write(testing::localize_request(id_, i, 0.5)));
      ASSERT_TRUE(stream->Read(&estimate));
    }
    stream->WritesDone();
    ASSERT_TRUE(stream->Finish().ok());
  }

  std::shared_ptr<testing::FakeLog> log_ = std::make_shared<testing::FakeLog>();
  std::unique_ptr<testing::ServerHarness> harness_;
  std::string id_;
};

TEST_F(SessionWatchTest, ShowsTheSessionsStatusPoseAndCounters) {
  const std::string out = run_watch(
      {id_, "--server", harness_->server().address(), "--count", "2", "--interval", "0.05"});
  // Not a terminal here: two blocks, one row each.
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 7) << out;
  EXPECT_NE(out.find(id_.substr(0, 8) + " room"), std::string::npos) << out;
  EXPECT_NE(out.find("LOCALIZED"), std::string::npos) << out;
  EXPECT_NE(out.find("   1.000    0.000     0.0"), std::string::npos) << out;  // 2 x 0.5 m
  EXPECT_NE(out.find("100.0 %"), std::string::npos) << out;
}

TEST_F(SessionWatchTest, AllListsEveryOpenSession) {
  const std::string second = harness_->create_session("room");
  const std::string out =
      run_watch({"--all", "--server", harness_->server().address(), "--count", "1"});
  EXPECT_NE(out.find(id_.substr(0, 8)), std::string::npos) << out;
  EXPECT_NE(out.find(second.substr(0, 8)), std::string::npos) << out;
}

TEST_F(SessionWatchTest, RefusesAnUnknownSessionAndAmbiguousArguments) {
  EXPECT_THROW(
      run_watch({std::string(32, 'a'), "--server", harness_->server().address(), "--count", "1"}),
      CommandError);
  EXPECT_THROW(run_watch({id_, "--all", "--server", harness_->server().address()}), CommandError);
  EXPECT_THROW(run_watch({"--server", harness_->server().address()}), CommandError);
}

}  // namespace
}  // namespace psoloc
