// bench sessions' runner against an in-process server: every session is created,
// timed and closed again (no timing assertions).
#include "tools/lab/load/open_sessions.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <memory>

#include "core/localize/localizer_config.h"
#include "core/sim/bundled_workspace.h"
#include "remote/client_config.h"
#include "tools/lab/load/bench_target.h"
#include "tools/lab/load/process_rss.h"

namespace psoloc {
namespace {

class OpenSessionsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    Result<std::unique_ptr<BenchTarget>> target =
        BenchTarget::start_in_process({}, Map(bundled_workspace()));
    ASSERT_TRUE(target.ok()) << target.error();
    target_ = std::move(*target);
  }

  OpenSessionsParams params(size_t sessions) const {
    OpenSessionsParams p;
    p.sessions = sessions;
    p.map_name = target_->map_name();
    p.config = to_client(default_preset());
    p.read_rss_kib = [] { return read_rss_kib(); };
    return p;
  }

  std::unique_ptr<BenchTarget> target_;
};

TEST_F(OpenSessionsTest, CreatesTimesAndClosesEverySession) {
  Result<OpenSessionsReport> report = run_open_sessions(target_->client(), params(4));
  ASSERT_TRUE(report.ok()) << report.error();
  EXPECT_EQ(report->sessions, 4U);
  EXPECT_EQ(report->create.count, 3U);  // the first one is reported apart
  EXPECT_GT(report->first_create_ms, 0.0);
  EXPECT_TRUE(report->rss_measured);
  EXPECT_GT(report->rss_after_all_kib, 0U);
  client::StatusOr<std::vector<client::SessionInfo>> open = target_->client().list_sessions();
  ASSERT_TRUE(open.ok());
  EXPECT_TRUE(open->empty());
  EXPECT_THAT(summary_line(*report), ::testing::HasSubstr("4 sessions"));
}

TEST_F(OpenSessionsTest, NamesTheMapWhenSessionsCannotBeCreated) {
  OpenSessionsParams p = params(2);
  p.map_name = "no-such-map";
  Result<OpenSessionsReport> report = run_open_sessions(target_->client(), p);
  ASSERT_FALSE(report.ok());
  EXPECT_THAT(report.error(), ::testing::HasSubstr("no-such-map"));
  EXPECT_FALSE(run_open_sessions(target_->client(), params(0)).ok());
}

}  // namespace
}  // namespace psoloc
