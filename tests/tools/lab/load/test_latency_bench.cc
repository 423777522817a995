// bench latency's runner: the remote run does the offline run's work (same
// estimates) and every scan is timed on both paths (no timing assertions).
#include "tools/lab/load/latency_bench.h"

#include <gtest/gtest.h>

#include <memory>

#include "core/sim/bundled_workspace.h"
#include "tools/lab/load/bench_target.h"

namespace psoloc {
namespace {

TEST(LatencyBench, EveryScanIsTimedAndMatchesTheOfflineRun) {
  InProcessServerParams server;
  server.threads = 2;
  Result<std::unique_ptr<BenchTarget>> target =
      BenchTarget::start_in_process(server, Map(bundled_workspace()));
  ASSERT_TRUE(target.ok()) << target.error();
  LatencyBenchParams params;
  params.scans = 12;
  params.seed = 5;
  params.map_name = (*target)->map_name();
  params.config = default_preset();
  Result<LatencyBenchReport> report = run_latency_bench((*target)->client(), params);
  ASSERT_TRUE(report.ok()) << report.error();
  ASSERT_EQ(report->rows.size(), 12U);
  EXPECT_EQ(report->mismatches, 0U);
  EXPECT_EQ(report->latency.count, 12U);
  EXPECT_EQ(report->offline.count, 12U);
  for (const LatencyRow& row : report->rows) {
    EXPECT_TRUE(row.same_as_offline) << "scan " << row.index << " " << row.status;
    EXPECT_GT(row.latency_ms, 0.0);
    EXPECT_GT(row.offline_ms, 0.0);
  }
  EXPECT_DOUBLE_EQ(report->p50_gap_ms, report->latency.p50_ms - report->offline.p50_ms);
}

TEST(LatencyBench, BadParametersNameTheField) {
  Result<std::unique_ptr<BenchTarget>> target =
      BenchTarget::start_in_process({}, Map(bundled_workspace()));
  ASSERT_TRUE(target.ok()) << target.error();
  LatencyBenchParams params;
  params.scans = 0;
  params.map_name = (*target)->map_name();
  EXPECT_NE(run_latency_bench((*target)->client(), params).error().find("scans"),
            std::string::npos);
  params.scans = 3;
  params.map_name = "absent";
  Result<LatencyBenchReport> missing = run_latency_bench((*target)->client(), params);
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().find("absent"), std::string::npos) << missing.error();
}

}  // namespace
}  // namespace psoloc
