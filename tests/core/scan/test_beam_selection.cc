#include "core/scan/beam_selection.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/geometry/angle.h"

namespace psoloc {
namespace {

Laser fan(int beams, double range) {
  Laser laser;
  laser.angle_increment_rad = deg_to_rad(4.0);
  laser.angle_min_rad = -0.5 * (beams - 1) * laser.angle_increment_rad;
  laser.range_min_m = 0.1;
  laser.range_max_m = 5.0;
  laser.ranges_m.assign(static_cast<size_t>(beams), static_cast<float>(range));
  return laser;
}

TEST(BeamSelection, NoReturnReadingsAreNeverWallPoints) {
  Scan scan;
  scan.lasers.push_back(fan(6, 2.0));
  auto& r = scan.lasers[0].ranges_m;
  r[0] = std::numeric_limits<float>::quiet_NaN();
  r[1] = std::numeric_limits<float>::infinity();
  r[2] = 5.0f;   // at range_max: no return
  r[3] = 0.05f;  // below range_min
  EXPECT_EQ(select_wall_points(scan, {}).size(), 2u);
}

TEST(BeamSelection, BeamsThatSawNoWallWithinTheUsableRangeAreFreeRaysToIt) {
  Scan scan;
  scan.lasers.push_back(fan(7, 2.0));
  scan.lasers[0].mount = Pose2(0.5, 0.0, 0.0);
  auto& r = scan.lasers[0].ranges_m;
  r[0] = std::numeric_limits<float>::quiet_NaN();  // unknown: says nothing
  r[1] = std::numeric_limits<float>::infinity();   // no return
  r[2] = 5.0f;                                     // at range_max: no return
  r[3] = 0.05f;                                    // below range_min: says nothing
  r[4] = 4.0f;                                     // a return beyond the usable 3.5 m
  r[5] = -std::numeric_limits<float>::infinity();  // too close to measure: says nothing
  BeamSelection selection;
  selection.max_usable_range_m = 3.5;
  const std::vector<BeamRay> rays = select_free_rays(scan, selection);
  ASSERT_EQ(rays.size(), 3u);
  for (const BeamRay& ray : rays) {
    // From the laser, as far as the beam is known to have gone: the usable range.
    EXPECT_FLOAT_EQ(ray.origin.x(), 0.5f);
    EXPECT_NEAR((ray.end - ray.origin).norm(), 3.5, 1e-5);
  }
  // Its direction is the beam's.
  const double a = scan.lasers[0].beam_angle(4);
  EXPECT_NEAR(rays[2].end.x(), 0.5 + 3.5 * std::cos(a), 1e-5);
  EXPECT_NEAR(rays[2].end.y(), 3.5 * std::sin(a), 1e-5);
  // Without a usable limit, a no return went as far as the laser reaches.
  const std::vector<BeamRay> unlimited = select_free_rays(scan, {});
  ASSERT_EQ(unlimited.size(), 2u);
  EXPECT_NEAR((unlimited[0].end - unlimited[0].origin).norm(), 5.0, 1e-5);
  // The wall points and the free rays never share a reading.
  EXPECT_EQ(select_wall_points(scan, selection).size() + rays.size(), 4u);
}

TEST(BeamSelection, CentralBeamsKeepsThePaperFov) {
  Scan scan;
  scan.lasers.push_back(fan(15, 2.0));
  BeamSelection selection;
  selection.central_beams = 11;  // FOV 44 deg
  const auto points = select_wall_points(scan, selection);
  ASSERT_EQ(points.size(), 11u);
  double max_angle = 0.0;
  for (const auto& p : points)
    max_angle = std::max(max_angle, static_cast<double>(std::abs(std::atan2(p.y(), p.x()))));
  EXPECT_NEAR(rad_to_deg(max_angle), 20.0, 1e-4);  // +-5 segments of 4 deg
}

TEST(BeamSelection, MaxRangeAndSubsamplingApply) {
  Scan scan;
  scan.lasers.push_back(fan(180, 2.0));
  scan.lasers[0].ranges_m[10] = 4.0f;
  BeamSelection selection;
  selection.max_usable_range_m = 3.5;
  EXPECT_EQ(select_wall_points(scan, selection).size(), 179u);
  selection.max_usable_range_m = 0.0;
  selection.max_beams_per_laser = 60;
  EXPECT_EQ(select_wall_points(scan, selection).size(), 60u);
}

TEST(BeamSelection, MountPoseMovesPointsIntoTheRobotFrame) {
  Scan scan;
  Laser laser = fan(1, 1.0);
  laser.angle_min_rad = 0.0;
  laser.mount = Pose2(0.1, 0.0, kPi / 2);  // looking left
  scan.lasers.push_back(laser);
  const auto points = select_wall_points(scan, {});
  ASSERT_EQ(points.size(), 1u);
  EXPECT_NEAR(points[0].x(), 0.1, 1e-6);
  EXPECT_NEAR(points[0].y(), 1.0, 1e-6);
}

TEST(ScanValidation, NamesTheField) {
  Scan scan;
  EXPECT_EQ(validate(scan).error(), "scan has no lasers");
  scan.lasers.push_back(fan(3, 1.0));
  scan.lasers.push_back(fan(3, 1.0));
  EXPECT_TRUE(validate(scan).ok());
  scan.lasers[1].angle_increment_rad = 0.0;
  EXPECT_EQ(validate(scan).error(),
            "scan.lasers[1].angle_increment is 0, must be > 0 and <= 6.283185307179586 rad (one "
            "turn)");
  scan.lasers[1].angle_increment_rad = 0.1;
  scan.lasers[1].range_max_m = 0.05;
  EXPECT_NE(validate(scan).error().find("scan.lasers[1].range_max"), std::string::npos);
  scan.lasers[1].range_max_m = 5.0;
  scan.lasers[0].ranges_m.clear();
  EXPECT_EQ(validate(scan).error(), "scan.lasers[0].ranges is empty");
  // Regression (fuzz_proto_localize_request): a finite but absurd mount overflowed
  // the float wall points.
  scan.lasers[0].ranges_m.assign(3, 1.0f);
  scan.lasers[0].mount.x = 7.3e133;
  EXPECT_NE(validate(scan).error().find("scan.lasers[0].mount is"), std::string::npos);
  scan.lasers[0].mount.x = 0.0;
  ASSERT_TRUE(validate(scan).ok());
  // Regression (fuzz_proto_localize_request, 2026-12-14): a finite but huge
  // increment made angle_min + i * increment infinite, a NaN wall point.
  scan.lasers[0].angle_increment_rad = 1e308;
  EXPECT_NE(validate(scan).error().find("scan.lasers[0].angle_increment is"), std::string::npos);
  scan.lasers[0].angle_increment_rad = 0.1;
  scan.lasers[0].angle_min_rad = -1e300;
  EXPECT_NE(validate(scan).error().find("scan.lasers[0].angle_min is"), std::string::npos);
  scan.lasers[0].angle_min_rad = -kPi;
  EXPECT_TRUE(validate(scan).ok());
}

TEST(ScanValidation, NanAndInfReadingsAreNoReturnANegativeOneIsAnError) {
  Scan scan;
  scan.lasers.push_back(fan(4, 1.0));
  scan.lasers[0].ranges_m = {1.0F, std::numeric_limits<float>::quiet_NaN(),
                             std::numeric_limits<float>::infinity(),
                             -std::numeric_limits<float>::infinity()};
  ASSERT_TRUE(validate(scan).ok());
  for (size_t i = 1; i < 4; ++i) EXPECT_FALSE(scan.lasers[0].is_return(i)) << i;
  scan.lasers[0].ranges_m[3] = -0.5F;
  EXPECT_EQ(validate(scan).error(),
            "scan.lasers[0].ranges[3] is -0.5, must be >= 0 (NaN or +-inf mean no return)");
}

}  // namespace
}  // namespace psoloc
