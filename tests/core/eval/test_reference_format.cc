// `psoloc eval --reference` accepts TUM and the reference-pose table, told apart by
// their columns, and refuses anything else naming the file and both layouts.

#include "core/eval/reference_format.h"

#include <gtest/gtest.h>

#include <cmath>

namespace psoloc {
namespace {

TEST(ReferenceFormat, ReadsTumAsTum) {
  // What `psoloc simulate --truth-out` writes: yaw 90 deg as qz = qw = sqrt(1/2).
  const std::string tum =
      format_tum_trajectory({{2.0, Pose2(1.0, 2.0, kPi / 2.0)}, {1.0, Pose2(0.5, 0.25, 0.0)}});
  Result<ReferenceTrajectory> r = parse_reference_trajectory("# truth\n" + tum, "truth.tum");
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r->format, ReferenceFormat::kTum);
  ASSERT_EQ(r->poses.size(), 2u);
  EXPECT_DOUBLE_EQ(r->poses[0].timestamp_s, 1.0);  // sorted by time
  EXPECT_NEAR(r->poses[1].pose.x, 1.0, 1e-9);
  EXPECT_NEAR(r->poses[1].pose.theta, kPi / 2.0, 1e-6);
}

TEST(ReferenceFormat, ReadsTheReferencePoseTable) {
  const std::string table =
      "# columns: scan_index ipc_timestamp ref_x ref_y ref_theta odom_x odom_y odom_theta gfs\n"
      "169 976052890.244111 0.600266 -0.0320327 -0.354665 0.698 -0.015 -0.463373 32.9068\n"
      "170 976052890.444111 0.700266 -0.0320327 -0.354665 0.798 -0.015 -0.463373 33.1068\n";
  Result<ReferenceTrajectory> r = parse_reference_trajectory(table, "intel.gfs_reference.txt");
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r->format, ReferenceFormat::kReferencePoses);
  ASSERT_EQ(r->poses.size(), 2u);
  EXPECT_DOUBLE_EQ(r->poses[0].timestamp_s, 976052890.244111);
  EXPECT_NEAR(r->poses[0].pose.x, 0.600266, 1e-12);
}

TEST(ReferenceFormat, RefusesWhatFitsNeitherNamingFileAndLine) {
  const auto error_of = [](const std::string& text) {
    Result<ReferenceTrajectory> r = parse_reference_trajectory(text, "ref.txt");
    EXPECT_FALSE(r.ok()) << text;
    return r.ok() ? std::string() : r.error();
  };
  // A Kümmerle relations file: 8 columns, but roll pitch yaw are no quaternion.
  const std::string relations = error_of("976052890.24 976052890.44 0.1 0.2 0 0 0 0.05\n");
  EXPECT_NE(relations.find("ref.txt:1: 8 columns but qx qy qz qw is not a unit quaternion"),
            std::string::npos)
      << relations;
  const std::string fraction = error_of("1.0 2.0 0.1 0.2 0 0 0 0.05 0.5\n");
  EXPECT_NE(fraction.find("9 columns but the first, the scan index, is '1.0'"), std::string::npos)
      << fraction;
  const std::string six = error_of("1 2 3 4 5 6\n");
  EXPECT_NE(six.find("ref.txt:1: 6 columns; expected TUM"), std::string::npos) << six;
  EXPECT_NE(six.find("reference-pose table"), std::string::npos) << six;
  const std::string carmen = error_of("FLASER 3 1.0 1.0 1.0 0 0 0 0 0 0 1.0 host 1.0\n");
  EXPECT_NE(carmen.find("'FLASER' is not a number"), std::string::npos) << carmen;
  const std::string empty = error_of("# nothing\n");
  EXPECT_NE(empty.find("ref.txt: no poses"), std::string::npos) << empty;
}

}  // namespace
}  // namespace psoloc
