// bench load's runner end to end against an in-process server: the counts add up
// (no timing assertions).
#include "tools/lab/load/load_run.h"

#include <gtest/gtest.h>

#include <memory>

#include "core/localize/localizer_config.h"
#include "core/sim/bundled_workspace.h"
#include "remote/client_config.h"
#include "tools/lab/load/bench_target.h"

namespace psoloc {
namespace {

class LoadRunTest : public ::testing::Test {
 protected:
  void SetUp() override {
    InProcessServerParams server;
    server.threads = 2;
    Result<std::unique_ptr<BenchTarget>> target =
        BenchTarget::start_in_process(server, Map(bundled_workspace()));
    ASSERT_TRUE(target.ok()) << target.error();
    target_ = std::move(*target);
  }

  LoadRunParams params(size_t sessions, double duration_s) const {
    LoadRunParams p;
    p.sessions = sessions;
    p.duration_s = duration_s;
    p.warmup_s = 0.0;
    p.map_name = target_->map_name();
    p.config = to_client(default_preset());
    return p;
  }

  std::unique_ptr<BenchTarget> target_;
};

TEST_F(LoadRunTest, ThreeRobotsForTwoSecondsAreAllAccountedFor) {
  std::vector<LoadProgress> ticks;
  LoadRunParams p = params(3, 2.0);
  p.monitor_period_s = 0.5;
  Result<LoadReport> report =
      run_load(target_->client(), p, [&](const LoadProgress& t) { ticks.push_back(t); });
  ASSERT_TRUE(report.ok()) << report.error();
  for (const std::string& e : report->errors) ADD_FAILURE() << e;
  EXPECT_EQ(report->error_count, 0U);
  EXPECT_EQ(report->sent, 3U * 12U);  // 2 s at 6.25 Hz
  ASSERT_EQ(report->robots.size(), 3U);
  for (const RobotTally& r : report->robots) {
    SCOPED_TRACE(r.session_id);
    EXPECT_EQ(r.sent, 12U);
    EXPECT_EQ(r.answered + r.dropped + r.coalesced, r.sent);
    EXPECT_EQ(r.lost, 0U);
    EXPECT_TRUE(r.counters_match) << "server scans " << r.server_scans << " answered "
                                  << r.server_answered << " dropped " << r.server_dropped;
  }
  EXPECT_EQ(report->lost, 0U);
  EXPECT_EQ(report->answered + report->dropped + report->coalesced, report->sent);
  // Every answered scan (no warm-up here) has a latency sample.
  EXPECT_EQ(report->latency.count, report->answered);
  EXPECT_GT(report->latency.p50_ms, 0.0);
  // The monitor ran while streaming and once at the end with the final totals.
  ASSERT_GE(ticks.size(), 2U);
  EXPECT_EQ(ticks.back().sent, report->sent);
  EXPECT_EQ(ticks.back().answered, report->answered);
  // The sessions are closed afterwards.
  client::StatusOr<std::vector<client::SessionInfo>> open = target_->client().list_sessions();
  ASSERT_TRUE(open.ok());
  EXPECT_TRUE(open->empty());
}

TEST_F(LoadRunTest, BadParametersNameTheField) {
  LoadRunParams p = params(0, 2.0);
  EXPECT_NE(run_load(target_->client(), p).error().find("sessions"), std::string::npos);
  p = params(1, 2.0);
  p.hz = -1.0;
  EXPECT_NE(run_load(target_->client(), p).error().find("hz"), std::string::npos);
  p = params(1, 2.0);
  p.map_name = "no-such-map";
  Result<LoadReport> missing = run_load(target_->client(), p);
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().find("no-such-map"), std::string::npos) << missing.error();
}

}  // namespace
}  // namespace psoloc
