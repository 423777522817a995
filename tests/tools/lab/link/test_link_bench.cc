// run_link_bench on a short schedule against an in-process server: the session
// survives a stall and a drop-out, keeps the odometry of the outage, resumes
// verified poses without a new global search, and the report says so.

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/localize/localizer_config.h"
#include "core/map/map.h"
#include "core/sim/bundled_workspace.h"
#include "tools/lab/link/link_bench.h"
#include "tools/lab/link/link_report.h"
#include "tools/lab/load/bench_target.h"

namespace psoloc {
namespace {

TEST(LinkBench, SessionSurvivesAStallAndADropOutWithoutLosingMotion) {
  Result<std::unique_ptr<BenchTarget>> target =
      BenchTarget::start_in_process(InProcessServerParams{}, Map(bundled_workspace()));
  ASSERT_TRUE(target.ok()) << target.error();
  LinkBenchParams params;
  params.map_name = (*target)->map_name();
  params.config = default_preset();
  params.clean_s = 3.0;
  params.run_s = 14.0;
  params.faults = {{LinkFault::Kind::kStall, 5.0, 1.0}, {LinkFault::Kind::kDropOut, 9.0, 1.0}};
  Result<LinkBenchReport> report = run_link_bench((*target)->address(), params);
  ASSERT_TRUE(report.ok()) << report.error();

  EXPECT_GT(report->scans_sent, 80u);
  EXPECT_GT(report->localized, report->scans_sent / 2);
  EXPECT_GE(report->reconnects, 1u) << "the drop-out cut the stream";
  ASSERT_EQ(report->faults.size(), 2u);
  for (const FaultOutcome& fault : report->faults) {
    SCOPED_TRACE(to_string(fault.fault.kind));
    EXPECT_GT(fault.scans_sent, 0u);
    EXPECT_GE(fault.recover_s, 0.0) << "estimates flowed again";
    EXPECT_TRUE(fault.resumed_localized);
    EXPECT_FALSE(fault.global_search_after) << "the server kept the session";
    ASSERT_GE(fault.odometry_gap_m, 0.0);
    EXPECT_LT(fault.odometry_gap_m, 0.15) << "the outage's motion was composed, not lost";
    EXPECT_TRUE(fault.pose_at_throughout) << "pose_at extrapolated through the fault";
    EXPECT_GE(fault.max_pose_age_s, fault.fault.duration_s * 0.5)
        << "no verified pose arrived during the fault, so its age grew";
  }
  EXPECT_GT(report->clean.count, 0u);
  // Every chunk waits at least mean - jitter each way on the delayed link, so each
  // estimate there took at least twice that, however busy the machine. Comparing
  // with the clean stretch instead measured the machine: the clean stretch is the
  // global search, and under load its median (40 ms) outran the tracked scans' on
  // the delayed link (34 ms).
  const double least_round_trip_ms =
      2.0 * std::max(0.0, params.delay.mean_ms - params.delay.jitter_ms);
  ASSERT_GT(least_round_trip_ms, 0.0);
  EXPECT_GE(report->impaired.p50_ms, least_round_trip_ms) << "the delay is on the link";

  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("link_bench_" + std::to_string(::getpid()));
  ASSERT_TRUE(write_link_report(dir.string(), params, *report, {"test", "machine", true}).ok());
  std::ifstream md(dir / "report.md");
  std::stringstream text;
  text << md.rdbuf();
  EXPECT_NE(text.str().find("| stall | 5.0 | 1.0 |"), std::string::npos) << text.str();
  EXPECT_NE(text.str().find("| drop-out | 9.0 | 1.0 |"), std::string::npos) << text.str();
  EXPECT_NE(text.str().find("indicative only"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(dir / "faults.csv"));
  std::filesystem::remove_all(dir);
}

TEST(LinkBench, RefusesOverlappingFaults) {
  LinkBenchParams params;
  params.clean_s = 1.0;
  params.run_s = 10.0;
  params.faults = {{LinkFault::Kind::kStall, 2.0, 3.0}, {LinkFault::Kind::kStall, 4.0, 1.0}};
  Result<LinkBenchReport> report = run_link_bench("127.0.0.1:1", params);
  ASSERT_FALSE(report.ok());
  EXPECT_NE(report.error().find("faults[1]"), std::string::npos) << report.error();
}

}  // namespace
}  // namespace psoloc
