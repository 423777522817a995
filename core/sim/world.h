#pragma once

// World: a simulated workspace for testing localization where it is hard. One
// definition holds the map (which is also the simulated world: no mapping error),
// the robot's path, and the world's look-alikes: the rigid motions ("twins") under
// which the start of the path has a place that looks the same. From the twins
// follows, for any sensor, the first scan that tells the truth from every
// look-alike (first_unique_step), so a bench can score coverage after it.
//
// The catalog of worlds is core/sim/worlds/worlds.h.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry/pose2.h"
#include "core/map/wall_map.h"
#include "core/sim/lidar_layout.h"

namespace psoloc {

struct World {
  std::string name;     // "twin_rectangle", the key for `psoloc simulate --world`
  std::string summary;  // one line: what repeats, and what breaks the repetition
  WallMap map;          // the world the scans are taken in, and the localizer's map
  // The path: true poses the robot passes through, world frame. Consecutive
  // waypoints are joined by straight moves (heading turning linearly along them),
  // cut into scans at most max_step_m and max_step_rad apart.
  std::vector<Pose2> waypoints;
  double max_step_m = 0.15;
  double max_step_rad = 0.2;
  // Rigid motions T of the map frame such that, near the start of the path, the
  // robot at T * p sees what it sees at p. The world's repeated structure, spelled
  // out: a robot that has seen only repeated structure cannot tell p from T * p.
  // Empty: nothing repeats.
  std::vector<Pose2> twins;
};

// The poses of every scan along the world's path: the waypoints and the evenly
// spaced poses between them, the first waypoint first.
std::vector<Pose2> world_path_steps(const World& world);

// When two scans count as the same observation: a beam differs when one reading
// is a return and the other is not, or both are returns more than range_m apart.
// Scans with fewer than min_distinct_beams differing beams are look-alikes. The
// defaults lie well above the bench's +-5 % range noise at the few metres these
// worlds measure, and a handful of beams is what one small feature shows.
struct LookAlikeTolerance {
  double range_m = 0.10;
  int min_distinct_beams = 3;
};

// True when the noise-free scans from a and b (same layout, same world) are
// look-alikes under the tolerance.
bool scans_look_alike(const World& world, const LidarLayout& layout, const Pose2& a, const Pose2& b,
                      const LookAlikeTolerance& tolerance = {});

// The index (into world_path_steps) of the first scan after which no twin can
// explain what the robot has seen: a twin hypothesis T follows the robot as
// T * p_i (the odometry moves both alike) and is ruled out at the first step
// where T * p_i leaves the map's free space or its scan does not look alike.
// The result is the step at which the last twin is ruled out; 0 when the first
// scan already rules out every twin (or there are none); nullopt when some twin
// is never ruled out along the whole path (the symmetric rectangle).
std::optional<size_t> first_unique_step(const World& world, const LidarLayout& layout,
                                        const LookAlikeTolerance& tolerance = {});

// The least distance, m, the worlds' paths keep from every wall: about a robot's
// radius and a margin.
inline constexpr double kMinClearanceM = 0.3;

// Checks the definition: a valid map, at least one waypoint, positive steps,
// every scan pose in the map's free space and at least min_clearance_m from every
// wall, and no straight move between scan poses crossing a wall. The message
// names the world and the offending step.
Status validate(const World& world, double min_clearance_m = kMinClearanceM);

}  // namespace psoloc
