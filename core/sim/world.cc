#include "core/sim/world.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/map/search_space.h"
#include "core/sim/lidar_simulator.h"

namespace psoloc {
namespace {

// The number of beams on which two scans of the same layout disagree.
int distinct_beams(const Scan& a, const Scan& b, double range_m) {
  int count = 0;
  for (size_t l = 0; l < a.lasers.size(); ++l) {
    const Laser& la = a.lasers[l];
    const Laser& lb = b.lasers[l];
    for (size_t i = 0; i < la.ranges_m.size(); ++i) {
      const bool ra = la.is_return(i);
      const bool rb = lb.is_return(i);
      if (ra != rb || (ra && std::abs(la.ranges_m[i] - lb.ranges_m[i]) > range_m)) ++count;
    }
  }
  return count;
}

double clearance(const std::vector<Segment>& walls, const Eigen::Vector2d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const Segment& s : walls) best = std::min(best, distance_to_segment(p, s));
  return best;
}

}  // namespace

std::vector<Pose2> world_path_steps(const World& world) {
  std::vector<Pose2> steps;
  if (world.waypoints.empty() || !(world.max_step_m > 0.0) || !(world.max_step_rad > 0.0)) {
    return steps;
  }
  steps.push_back(world.waypoints.front());
  for (size_t w = 1; w < world.waypoints.size(); ++w) {
    const Pose2& a = world.waypoints[w - 1];
    const Pose2& b = world.waypoints[w];
    const double turn = angle_diff(b.theta, a.theta);
    const double pieces =
        std::max({1.0, std::ceil(std::hypot(b.x - a.x, b.y - a.y) / world.max_step_m),
                  std::ceil(std::abs(turn) / world.max_step_rad)});
    const int n = static_cast<int>(pieces);
    for (int k = 1; k <= n; ++k) {
      const double f = static_cast<double>(k) / pieces;
      steps.push_back(
          {a.x + f * (b.x - a.x), a.y + f * (b.y - a.y), normalize_angle(a.theta + f * turn)});
    }
  }
  return steps;
}

bool scans_look_alike(const World& world, const LidarLayout& layout, const Pose2& a, const Pose2& b,
                      const LookAlikeTolerance& tolerance) {
  const RayWorld rays = RayWorld::from_walls(world.map);
  return distinct_beams(simulate_scan(rays, a, layout), simulate_scan(rays, b, layout),
                        tolerance.range_m) < tolerance.min_distinct_beams;
}

std::optional<size_t> first_unique_step(const World& world, const LidarLayout& layout,
                                        const LookAlikeTolerance& tolerance) {
  const std::vector<Pose2> steps = world_path_steps(world);
  const RayWorld rays = RayWorld::from_walls(world.map);
  const std::unique_ptr<SearchSpace> free_space = make_search_space(world.map);
  std::vector<Scan> truth;
  truth.reserve(steps.size());
  for (const Pose2& p : steps) truth.push_back(simulate_scan(rays, p, layout));
  size_t last_ruled_out = 0;
  for (const Pose2& twin : world.twins) {
    size_t ruled_out = steps.size();
    for (size_t i = 0; i < steps.size(); ++i) {
      const Pose2 image = twin * steps[i];
      if (!free_space->contains(image.translation()) ||
          distinct_beams(truth[i], simulate_scan(rays, image, layout), tolerance.range_m) >=
              tolerance.min_distinct_beams) {
        ruled_out = i;
        break;
      }
    }
    if (ruled_out == steps.size()) return std::nullopt;
    last_ruled_out = std::max(last_ruled_out, ruled_out);
  }
  return last_ruled_out;
}

Status validate(const World& world, double min_clearance_m) {
  const std::string where = "world " + world.name + ": ";
  if (Status s = validate(world.map); !s.ok()) return make_error(where + "map: " + s.error());
  if (world.waypoints.empty()) return make_error(where + "no waypoints");
  if (!(world.max_step_m > 0.0) || !(world.max_step_rad > 0.0)) {
    return make_error(where + "max_step_m and max_step_rad must be > 0");
  }
  // A move shorter than twice the clearance cannot pass through a wall that both
  // of its ends keep min_clearance_m away from.
  if (!(world.max_step_m < 2.0 * min_clearance_m)) {
    return make_error(where + "max_step_m must be < twice the clearance checked");
  }
  const std::vector<Segment> walls = world.map.walls();
  const std::unique_ptr<SearchSpace> free_space = make_search_space(world.map);
  const std::vector<Pose2> steps = world_path_steps(world);
  for (size_t i = 0; i < steps.size(); ++i) {
    const Eigen::Vector2d p = steps[i].translation();
    const std::string step = "step " + std::to_string(i) + " (" + std::to_string(p.x()) + ", " +
                             std::to_string(p.y()) + ")";
    if (!free_space->contains(p)) return make_error(where + step + " is outside the free space");
    if (const double c = clearance(walls, p); c < min_clearance_m) {
      return make_error(where + step + " is " + std::to_string(c) + " m from a wall");
    }
  }
  return Status::Ok();
}

}  // namespace psoloc
