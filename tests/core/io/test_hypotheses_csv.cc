// The hypotheses companion of a run report: the writer and the reader share one
// column definition, a hypothesis without covariance stays without one, and bad
// files fail with the file and line.

#include "core/io/hypotheses_csv.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace psoloc {
namespace {

std::filesystem::path temp_file(const std::string& name) {
  return std::filesystem::temp_directory_path() /
         ("psoloc_hyp_csv_" + std::to_string(::getpid()) + "_" + name);
}

TEST(HypothesesCsv, PathSitsBesideTheReport) {
  EXPECT_EQ(hypotheses_csv_path("/tmp/run/scans.csv"), "/tmp/run/scans.hypotheses.csv");
  EXPECT_EQ(hypotheses_csv_path("scans"), "scans.hypotheses.csv");
}

TEST(HypothesesCsv, RowsRoundTripWithAndWithoutCovariance) {
  PoseHypothesis a;
  a.pose = Pose2(1.25, -2.5, 0.75);
  a.covariance << 0.04, 0.01, 0.002, 0.01, 0.09, -0.003, 0.002, -0.003, 0.0004;
  a.evidence = 12.5;
  a.share = 0.7;
  PoseHypothesis b;  // no covariance: a zero matrix
  b.pose = Pose2(-3.0, 4.0, -3.0);
  b.share = 0.3;
  const std::filesystem::path path = temp_file("rows.csv");
  std::FILE* f = std::fopen(path.c_str(), "w");
  ASSERT_NE(f, nullptr);
  write_hypotheses_header(f);
  write_hypotheses_rows(f, 0, {});  // a scan without hypotheses writes no row
  write_hypotheses_rows(f, 7, {a, b});
  std::fclose(f);

  const Result<std::vector<HypothesisRow>> rows = read_hypotheses_csv(path);
  ASSERT_TRUE(rows.ok()) << rows.error();
  ASSERT_EQ(rows->size(), 2u);
  const HypothesisRow& r0 = (*rows)[0];
  EXPECT_EQ(r0.scan, 7u);
  EXPECT_EQ(r0.rank, 1u);
  EXPECT_NEAR(r0.pose.x, 1.25, 1e-9);
  EXPECT_NEAR(r0.pose.theta, 0.75, 1e-9);
  EXPECT_NEAR(r0.share, 0.7, 1e-9);
  EXPECT_NEAR(r0.evidence, 12.5, 1e-9);
  ASSERT_TRUE(r0.covariance.has_value());
  EXPECT_TRUE(r0.covariance->isApprox(a.covariance, 1e-8)) << *r0.covariance;
  const HypothesisRow& r1 = (*rows)[1];
  EXPECT_EQ(r1.rank, 2u);
  EXPECT_NEAR(r1.pose.y, 4.0, 1e-9);
  EXPECT_FALSE(r1.covariance.has_value());
  std::filesystem::remove(path);
}

TEST(HypothesesCsv, BadFilesNameTheFileAndLine) {
  const std::filesystem::path path = temp_file("bad.csv");
  std::ofstream(path) << "scan,x,y\n1,2,3\n";
  Result<std::vector<HypothesisRow>> rows = read_hypotheses_csv(path);
  ASSERT_FALSE(rows.ok());
  EXPECT_NE(rows.error().find(path.string()), std::string::npos) << rows.error();
  EXPECT_NE(rows.error().find("rank"), std::string::npos) << rows.error();

  std::ofstream(path) << kHypothesesCsvHeader << "\n1,1,0,0,0,abc,0,,,,,,\n";
  rows = read_hypotheses_csv(path);
  ASSERT_FALSE(rows.ok());
  EXPECT_NE(rows.error().find(path.string() + ":2"), std::string::npos) << rows.error();

  std::ofstream(path) << kHypothesesCsvHeader << "\n1,1,0,0\n";
  rows = read_hypotheses_csv(path);
  ASSERT_FALSE(rows.ok());
  EXPECT_NE(rows.error().find("expected 13 fields"), std::string::npos) << rows.error();
  std::filesystem::remove(path);

  EXPECT_FALSE(read_hypotheses_csv(temp_file("missing.csv")).ok());
}

}  // namespace
}  // namespace psoloc
