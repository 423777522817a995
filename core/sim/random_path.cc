#include "core/sim/random_path.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include "core/common/random.h"
#include "core/geometry/angle.h"
#include "core/geometry/cross.h"
#include "core/map/search_space.h"

namespace psoloc {
namespace {

// Draws before giving up: a start with the clearance, and a heading with room for
// a leg. The worlds' free space keeping the clearance is a large share of their
// area, so these are never reached there; they bound the work on a map with none.
constexpr int kStartDraws = 10000;
constexpr int kHeadingDraws = 256;
// Bisection steps for a leg's reach: max_leg_m / 2^40 is far below a millimetre.
constexpr int kReachBisections = 40;
// Legs keep this much more than the clearance, so that the rounding of the scan
// poses interpolated along them never brings one under it.
constexpr double kClearanceMarginM = 1e-3;

// True when segment pq and s cross or touch (collinear ones count as crossing:
// conservative, and a random heading is never exactly collinear).
bool segments_intersect(const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Segment& s) {
  const double d1 = cross(q - p, s.a - p);
  const double d2 = cross(q - p, s.b - p);
  const double d3 = cross(s.b - s.a, p - s.a);
  const double d4 = cross(s.b - s.a, q - s.a);
  return ((d1 > 0.0) != (d2 > 0.0) || d1 == 0.0 || d2 == 0.0) &&
         ((d3 > 0.0) != (d4 > 0.0) || d3 == 0.0 || d4 == 0.0);
}

// The least distance between the segment pq and any wall: 0 when they cross,
// else the least of the four endpoint-to-segment distances. O(walls).
double segment_clearance(const std::vector<Segment>& walls, const Eigen::Vector2d& p,
                         const Eigen::Vector2d& q) {
  double best = std::numeric_limits<double>::infinity();
  const Segment pq{p, q};
  for (const Segment& s : walls) {
    if (segments_intersect(p, q, s)) return 0.0;
    best = std::min({best, distance_to_segment(p, s), distance_to_segment(q, s),
                     distance_to_segment(s.a, pq), distance_to_segment(s.b, pq)});
  }
  return best;
}

}  // namespace

Status validate(const RandomPathOptions& o) {
  const std::string where = "RandomPathOptions.";
  if (!std::isfinite(o.length_m) || o.length_m < 0.0) {
    return make_error(where + "length_m must be finite and >= 0 (got " +
                      std::to_string(o.length_m) + ")");
  }
  if (!std::isfinite(o.min_leg_m) || !(o.min_leg_m > 0.0)) {
    return make_error(where + "min_leg_m must be > 0 (got " + std::to_string(o.min_leg_m) + ")");
  }
  if (!std::isfinite(o.max_leg_m) || !(o.max_leg_m >= o.min_leg_m)) {
    return make_error(where + "max_leg_m must be finite and >= min_leg_m (got " +
                      std::to_string(o.max_leg_m) + ")");
  }
  if (!std::isfinite(o.min_clearance_m) || !(o.min_clearance_m > 0.0)) {
    return make_error(where + "min_clearance_m must be > 0 (got " +
                      std::to_string(o.min_clearance_m) + ")");
  }
  return Status::Ok();
}

double path_length_m(const std::vector<Pose2>& waypoints) {
  double length = 0.0;
  for (size_t i = 1; i < waypoints.size(); ++i) {
    length += (waypoints[i].translation() - waypoints[i - 1].translation()).norm();
  }
  return length;
}

Result<std::vector<Pose2>> random_waypoints(const World& world, uint64_t seed,
                                            const RandomPathOptions& options) {
  if (Status s = validate(options); !s.ok()) return make_error(s.error());
  if (Status s = validate(world.map); !s.ok()) {
    return make_error("world " + world.name + ": map: " + s.error());
  }
  const std::vector<Segment> walls = world.map.walls();
  const std::unique_ptr<SearchSpace> free_space = make_search_space(world.map);
  const double clearance = options.min_clearance_m + kClearanceMarginM;
  const auto keeps_clearance = [&](const Eigen::Vector2d& p, const Eigen::Vector2d& q) {
    return free_space->contains(q) && segment_clearance(walls, p, q) >= clearance;
  };
  const double length = options.length_m > 0.0 ? options.length_m : path_length_m(world.waypoints);
  Rng rng(seed);

  // The start: uniform in the free space, kept where it has the clearance.
  std::optional<Eigen::Vector2d> start;
  for (int draw = 0; draw < kStartDraws && !start; ++draw) {
    const Eigen::Vector2d p = free_space->sample(rng);
    if (free_space->contains(p) && segment_clearance(walls, p, p) >= clearance) start = p;
  }
  if (!start) {
    return make_error("world " + world.name + ": no start " +
                      std::to_string(options.min_clearance_m) + " m from every wall in " +
                      std::to_string(kStartDraws) + " draws");
  }

  std::vector<Pose2> waypoints;
  Eigen::Vector2d at = *start;
  double driven = 0.0;
  while (length - driven >= options.min_leg_m) {
    const double longest = std::min(options.max_leg_m, length - driven);
    // A heading, and how far along it the robot keeps the clearance (up to
    // `longest`): a shorter leg along a heading keeps it when a longer one does.
    std::optional<double> heading;
    double reach = 0.0;
    for (int draw = 0; draw < kHeadingDraws && !heading; ++draw) {
      const double h = rng.uniform(-kPi, kPi);
      const Eigen::Vector2d u(std::cos(h), std::sin(h));
      if (!keeps_clearance(at, at + options.min_leg_m * u)) continue;
      double lo = options.min_leg_m;
      double hi = longest;
      if (!keeps_clearance(at, at + hi * u)) {
        for (int k = 0; k < kReachBisections; ++k) {
          const double mid = 0.5 * (lo + hi);
          (keeps_clearance(at, at + mid * u) ? lo : hi) = mid;
        }
        hi = lo;
      }
      heading = h;
      reach = hi;
    }
    if (!heading) {
      if (!waypoints.empty()) break;  // a dead end: the path ends here, shorter
      return make_error("world " + world.name + ": no leg of " + std::to_string(options.min_leg_m) +
                        " m keeps " + std::to_string(options.min_clearance_m) +
                        " m from every wall at (" + std::to_string(at.x()) + ", " +
                        std::to_string(at.y()) + ")");
    }
    const double leg = rng.uniform(options.min_leg_m, reach);
    // The start facing the first leg, then before each later leg the turn on the spot.
    waypoints.emplace_back(at.x(), at.y(), *heading);
    at += leg * Eigen::Vector2d(std::cos(*heading), std::sin(*heading));
    waypoints.emplace_back(at.x(), at.y(), *heading);
    driven += leg;
  }
  if (waypoints.empty()) waypoints.emplace_back(at.x(), at.y(), rng.uniform(-kPi, kPi));
  return waypoints;
}

Result<World> with_random_path(const World& world, uint64_t seed,
                               const RandomPathOptions& options) {
  Result<std::vector<Pose2>> waypoints = random_waypoints(world, seed, options);
  if (!waypoints.ok()) return make_error(waypoints.error());
  World out = world;
  out.waypoints = std::move(waypoints).value();
  if (Status s = validate(out, options.min_clearance_m); !s.ok()) {
    return make_error(s.error() + " (random path " + std::to_string(seed) + ")");
  }
  return out;
}

}  // namespace psoloc
