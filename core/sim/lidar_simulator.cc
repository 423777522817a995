#include "core/sim/lidar_simulator.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/geometry/cross.h"

namespace psoloc {
namespace {

// Ray/segment intersection parameter t (ray o + t d), or +inf. Parallel rays miss.
double hit_segment(const Eigen::Vector2d& o, const Eigen::Vector2d& d, const Segment& s) {
  const Eigen::Vector2d e = s.b - s.a;
  const double denom = cross(d, e);
  if (std::abs(denom) < 1e-15) return std::numeric_limits<double>::infinity();
  const Eigen::Vector2d w = s.a - o;
  const double t = cross(w, e) / denom;
  const double u = cross(w, d) / denom;
  constexpr double kEndTolerance = 1e-12;  // a beam through a shared corner still hits
  if (t <= 0.0 || u < -kEndTolerance || u > 1.0 + kEndTolerance) {
    return std::numeric_limits<double>::infinity();
  }
  return t;
}

// Ray/circle intersection (first crossing from outside), or +inf.
double hit_circle(const Eigen::Vector2d& o, const Eigen::Vector2d& d, const Circle& c) {
  const Eigen::Vector2d f = o - c.center;
  const double b = f.dot(d);
  const double disc = b * b - (f.squaredNorm() - c.radius_m * c.radius_m);
  if (disc < 0.0) return std::numeric_limits<double>::infinity();
  const double root = std::sqrt(disc);
  const double t0 = -b - root;
  if (t0 > 0.0) return t0;
  const double t1 = -b + root;  // origin inside the circle: its far side
  return t1 > 0.0 ? t1 : std::numeric_limits<double>::infinity();
}

}  // namespace

double cast_ray(const RayWorld& world, const Eigen::Vector2d& origin, double angle_rad,
                double max_range_m) {
  const Eigen::Vector2d d(std::cos(angle_rad), std::sin(angle_rad));
  double best = std::numeric_limits<double>::infinity();
  for (const Segment& s : world.segments) best = std::min(best, hit_segment(origin, d, s));
  for (const Circle& c : world.circles) best = std::min(best, hit_circle(origin, d, c));
  return best <= max_range_m ? best : std::numeric_limits<double>::infinity();
}

Scan simulate_scan(const RayWorld& world, const Pose2& robot_pose, const LidarLayout& layout,
                   double timestamp_s) {
  Scan scan;
  scan.timestamp_s = timestamp_s;
  scan.lasers.reserve(layout.lasers.size());
  for (const LaserSpec& spec : layout.lasers) {
    Laser laser = make_laser(spec);
    const Pose2 laser_pose = robot_pose * spec.mount;
    for (size_t i = 0; i < laser.ranges_m.size(); ++i) {
      const double angle = laser_pose.theta + laser.beam_angle(i);
      const double t = cast_ray(world, laser_pose.translation(), angle, spec.range_max_m);
      const bool usable = std::isfinite(t) && t >= spec.range_min_m && t < spec.range_max_m;
      laser.ranges_m[i] = static_cast<float>(usable ? t : spec.range_max_m);
    }
    scan.lasers.push_back(std::move(laser));
  }
  return scan;
}

}  // namespace psoloc
