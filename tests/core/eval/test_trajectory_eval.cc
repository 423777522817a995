#include "core/eval/trajectory_eval.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "tests/support/pose_matchers.h"
#include "tests/support/shared_data.h"

namespace psoloc {
namespace {

using ::psoloc::testing::PoseNear;

Trajectory circle(int n) {
  Trajectory t;
  for (int i = 0; i < n; ++i) {
    const double a = 0.1 * i;
    t.push_back(
        {100.0 + 0.2 * i, Pose2(3.0 * std::cos(a), 2.0 * std::sin(a), normalize_angle(a + 1.0))});
  }
  return t;
}

std::string to_tum(const Trajectory& t) {
  std::ostringstream out;
  out.precision(9);
  out << "# t x y z qx qy qz qw\n";
  for (const StampedPose& p : t) {
    out << p.timestamp_s << ' ' << p.pose.x << ' ' << p.pose.y << " 0 0 0 "
        << std::sin(p.pose.theta / 2) << ' ' << std::cos(p.pose.theta / 2) << '\n';
  }
  return out.str();
}

TEST(TrajectoryEval, TumRoundTrip) {
  const Trajectory t = circle(20);
  Result<Trajectory> read = parse_tum_trajectory(to_tum(t), "t.tum");
  ASSERT_TRUE(read.ok()) << read.error();
  ASSERT_EQ(read->size(), t.size());
  for (size_t i = 0; i < t.size(); ++i) {
    EXPECT_NEAR((*read)[i].timestamp_s, t[i].timestamp_s, 1e-9);
    EXPECT_THAT((*read)[i].pose, PoseNear(t[i].pose, 1e-6, 1e-6));
  }
  Result<Trajectory> bad = parse_tum_trajectory("1 2 3\n", "bad.tum");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().find("bad.tum:1"), std::string::npos);
}

TEST(TrajectoryEval, TumWriterRoundTripsThroughTheReader) {
  const Trajectory t = circle(20);
  const std::string text = format_tum_trajectory(t);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 20);
  // A yaw-only quaternion: z, qx, qy are 0.
  EXPECT_EQ(text.substr(0, text.find('\n')).find("100.000000 3.000000 0.000000 0 0 0 "), 0u);
  Result<Trajectory> read = parse_tum_trajectory(text, "t.tum");
  ASSERT_TRUE(read.ok()) << read.error();
  ASSERT_EQ(read->size(), t.size());
  for (size_t i = 0; i < t.size(); ++i) {
    EXPECT_NEAR((*read)[i].timestamp_s, t[i].timestamp_s, 1e-6);
    EXPECT_THAT((*read)[i].pose, PoseNear(t[i].pose, 1e-6, 1e-8));
  }
  const Status unwritable = write_tum_trajectory(t, "/nonexistent-dir/t.tum");
  ASSERT_FALSE(unwritable.ok());
  EXPECT_NE(unwritable.error().find("/nonexistent-dir/t.tum"), std::string::npos);
}

TEST(TrajectoryEval, AbsoluteErrorsOfAKnownOffsetAndAlignment) {
  const Trajectory reference = circle(30);
  Trajectory estimate = reference;
  for (StampedPose& p : estimate) p.pose.x += 0.1;  // 10 cm everywhere
  Result<AbsoluteErrors> e = absolute_errors(estimate, reference, false);
  ASSERT_TRUE(e.ok()) << e.error();
  EXPECT_EQ(e->matched, 30U);
  EXPECT_NEAR(e->translation_m.mean, 0.1, 1e-9);
  EXPECT_NEAR(e->rotation_rad.max, 0.0, 1e-12);

  // An estimate in another frame: alignment finds the frame and leaves ~0 error.
  const Pose2 frame(5.0, -2.0, 0.7);
  Trajectory moved = reference;
  for (StampedPose& p : moved) p.pose = frame * p.pose;
  Result<AbsoluteErrors> aligned = absolute_errors(moved, reference, true);
  ASSERT_TRUE(aligned.ok()) << aligned.error();
  EXPECT_THAT(aligned->alignment, PoseNear(frame.inverse(), 1e-9, 1e-9));
  EXPECT_LT(aligned->translation_m.max, 1e-9);
  EXPECT_LT(aligned->rotation_rad.max, 1e-9);
  EXPECT_FALSE(absolute_errors(moved, Trajectory{}, false).ok());
}

TEST(TrajectoryEval, RelationErrorsOfKnownPerturbations) {
  const Trajectory truth = circle(40);
  std::vector<Relation> relations;
  for (size_t i = 0; i + 1 < truth.size(); ++i) {
    relations.push_back({truth[i].timestamp_s, truth[i + 1].timestamp_s,
                         Pose2::between(truth[i].pose, truth[i + 1].pose)});
  }
  relations.push_back({1.0, 2.0, Pose2()});  // no poses at these times
  // Every estimated step is off by (3 cm forward, 1 deg) in its own frame.
  const Pose2 error(0.03, 0.0, deg_to_rad(1.0));
  Trajectory estimate{truth[0]};
  for (size_t i = 1; i < truth.size(); ++i) {
    estimate.push_back(
        {truth[i].timestamp_s,
         estimate.back().pose * Pose2::between(truth[i - 1].pose, truth[i].pose) * error});
  }
  const RelationErrors e = relation_errors(estimate, relations);
  EXPECT_EQ(e.relations, 40U);
  EXPECT_EQ(e.evaluated, 39U);
  EXPECT_NEAR(e.coverage, 39.0 / 40.0, 1e-12);
  EXPECT_NEAR(e.translation_m.mean, 0.03, 1e-9);
  EXPECT_NEAR(e.translation_m.stddev, 0.0, 1e-9);
  EXPECT_NEAR(e.rotation_rad.mean, deg_to_rad(1.0), 1e-9);
  // The reference itself has zero relation error.
  EXPECT_LT(relation_errors(truth, relations).translation_m.max, 1e-12);
}

TEST(TrajectoryEval, RelationCoverageWithinTheTrajectorySpanCountsOnlyReachablePairs) {
  // A run on the first part of a log: pairs beyond its last scan cannot be covered.
  const Trajectory truth = circle(40);  // t = 100.0 ... 107.8
  std::vector<Relation> relations;
  for (size_t i = 0; i + 1 < truth.size(); ++i) {
    relations.push_back({truth[i].timestamp_s, truth[i + 1].timestamp_s,
                         Pose2::between(truth[i].pose, truth[i + 1].pose)});
  }
  Trajectory slice(truth.begin(), truth.begin() + 10);  // 9 pairs inside
  slice.erase(slice.begin() + 5);                       // one scan without a pose: 2 pairs lost
  const RelationErrors e = relation_errors(slice, relations);
  EXPECT_EQ(e.relations, 39U);
  EXPECT_EQ(e.within_span, 9U);
  EXPECT_EQ(e.evaluated, 7U);
  EXPECT_NEAR(e.coverage, 7.0 / 39.0, 1e-12);
  EXPECT_NEAR(e.span_coverage, 7.0 / 9.0, 1e-12);
  EXPECT_EQ(relation_errors(Trajectory{}, relations).within_span, 0U);
}

TEST(TrajectoryEval, ScanCoverageCountsScansWithAPose) {
  Trajectory t = circle(10);
  t.erase(t.begin() + 3);
  std::vector<double> times;
  for (int i = 0; i < 10; ++i) times.push_back(100.0 + 0.2 * i);
  times.push_back(500.0);  // a scan far after the trajectory
  const ScanCoverage c = scan_coverage(t, times);
  EXPECT_EQ(c.scans, 11U);
  EXPECT_EQ(c.with_pose, 9U);
  EXPECT_NEAR(c.coverage, 9.0 / 11.0, 1e-12);
  EXPECT_EQ(scan_coverage(t, {}).coverage, 0.0);
}

TEST(TrajectoryEval, FindPoseRespectsTolerance) {
  const Trajectory t = circle(5);
  EXPECT_TRUE(find_pose(t, 100.2 + 4e-6, 1e-5).has_value());
  EXPECT_FALSE(find_pose(t, 100.2 + 2e-5, 1e-5).has_value());
  EXPECT_FALSE(find_pose(Trajectory{}, 0.0, 1.0).has_value());
}

// The README's check: intel's GMapping reference poses against Kümmerle's
// relations, 90 pairs, 0.036 m / 0.42 deg mean error.
TEST(TrajectoryEval, IntelReferencePosesAgreeWithRelations) {
  PSOLOC_REQUIRE_SHARED_FILE("data/reference_poses/intel.gfs_reference.txt");
  PSOLOC_REQUIRE_SHARED_FILE("data/kuemmerle_slam_benchmark/intel.relations");
  Result<Trajectory> reference = read_reference_poses(
      ::psoloc::testing::shared_file("data/reference_poses/intel.gfs_reference.txt"));
  ASSERT_TRUE(reference.ok()) << reference.error();
  EXPECT_EQ(reference->size(), 910U);
  Result<std::vector<Relation>> relations = read_relations(
      ::psoloc::testing::shared_file("data/kuemmerle_slam_benchmark/intel.relations"));
  ASSERT_TRUE(relations.ok()) << relations.error();
  EXPECT_EQ(relations->size(), 2984U);
  const RelationErrors e = relation_errors(*reference, *relations);
  EXPECT_EQ(e.evaluated, 90U);
  EXPECT_NEAR(e.translation_m.mean, 0.036, 0.0015);
  EXPECT_NEAR(rad_to_deg(e.rotation_rad.mean), 0.42, 0.015);
}

}  // namespace
}  // namespace psoloc
