// The CI-sized soak (issue 6): 20 sessions for 60 s against an in-process server,
// RSS sampled every 5 s. The same run_soak() as `psoloc-lab bench soak`; ctest label
// "soak" (about 65 s wall). The 50-session, 10-minute soak is run by hand:
// scripts/reliability-report.sh.
#include "tools/lab/load/soak_run.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <memory>

#include "core/sim/bundled_workspace.h"
#include "remote/client_config.h"
#include "tests/support/sanitizers.h"
#include "tools/lab/load/bench_target.h"

namespace psoloc {
namespace {

TEST(SoakCi, TwentySessionsForSixtySecondsStayFlatAndLoseNothing) {
  InProcessServerParams server;
  Result<std::unique_ptr<BenchTarget>> target =
      BenchTarget::start_in_process(server, Map(bundled_workspace()));
  ASSERT_TRUE(target.ok()) << target.error();
  SoakParams params;
  params.load.sessions = 20;
  params.load.duration_s = 60.0;
  params.load.map_name = (*target)->map_name();
  params.load.config = to_client(default_preset());
  params.sample_period_s = 5.0;
  params.rss_warmup_s = 15.0;
  Result<SoakReport> report = run_soak((*target)->client(), params);
  ASSERT_TRUE(report.ok()) << report.error();
  for (const std::string& f : report->failures) {
    if (testing::kAddressSanitizer && f.rfind("RSS not flat", 0) == 0) continue;
    ADD_FAILURE() << f;
  }
  if (testing::kAddressSanitizer) {
    std::printf("[note] %s: %s\n", testing::kRssUnderAsanMessage, report->rss.message.c_str());
  } else {
    EXPECT_TRUE(report->passed());
    EXPECT_TRUE(report->rss.flat) << report->rss.message;
  }
  EXPECT_GE(report->samples.size(), 10U);
  EXPECT_EQ(report->load.sent, 20U * 375U);  // 60 s at 6.25 Hz
  EXPECT_EQ(report->load.lost, 0U);
  for (const RobotTally& r : report->load.robots) {
    EXPECT_EQ(r.answered, r.sent - r.dropped - r.coalesced) << r.session_id;
  }
  RecordProperty("rss", report->rss.message);
}

}  // namespace
}  // namespace psoloc
