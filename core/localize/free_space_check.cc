#include "core/localize/free_space_check.h"

#include <algorithm>
#include <cmath>

namespace psoloc {

FreeSpaceCheck free_space_check_for(const Map& map, const DistanceConfig& distance) {
  const double half_diagonal = std::sqrt(0.5);  // of a unit square
  double structure_m = 0.0;
  switch (distance.mode) {
    case DistanceMode::kEquidistantPoints:
      structure_m = 0.5 * distance.point_spacing_m;
      break;
    case DistanceMode::kDistanceField:
    case DistanceMode::kExactSegments:
      structure_m = half_diagonal * distance.field_resolution_m;
      break;
  }
  double map_m = 0.0;
  if (const auto* grid = std::get_if<OccupancyGrid>(&map)) {
    map_m = half_diagonal * grid->resolution_m;
  }
  FreeSpaceCheck check;
  check.touch_m = std::max(map_m, structure_m);
  return check;
}

bool crosses_wall(const BeamRay& beam, const Pose2& pose, const NearestWallDistance& distance,
                  const FreeSpaceCheck& check) {
  const Eigen::Vector2d origin = pose * beam.origin.cast<double>();
  const Eigen::Vector2d end = pose * beam.end.cast<double>();
  const double length = (end - origin).norm();
  if (length <= check.end_margin_m) return false;
  const Eigen::Vector2d direction = (end - origin) / length;
  // Sphere tracing: no wall is nearer than the distance, so a step of it never
  // jumps over one, and every step is at least touch_m.
  for (double t = check.touch_m; t < length - check.end_margin_m;) {
    const double d = distance.distance(origin + t * direction);
    if (d < check.touch_m) return true;
    t += d;
  }
  return false;
}

double depth_behind_wall(const BeamRay& beam, const Pose2& pose,
                         const NearestWallDistance& distance, const FreeSpaceCheck& check) {
  const Eigen::Vector2d origin = pose * beam.origin.cast<double>();
  const Eigen::Vector2d end = pose * beam.end.cast<double>();
  const double length = (end - origin).norm();
  if (length <= check.touch_m) return 0.0;
  const Eigen::Vector2d direction = (end - origin) / length;
  double t = check.touch_m;
  double d = 0.0;
  for (; t < length; t += d) {
    d = distance.distance(origin + t * direction);
    if (d < check.touch_m) break;
  }
  if (t >= length) return 0.0;
  // Touching: on at steps of touch_m to the bottom of the valley, where the ray
  // crosses. A ray that reaches its end still nearing the wall ends on it (a
  // grazing beam on its wall), not behind it.
  double crossing_t = t;
  double nearest = d;
  for (t += check.touch_m; t < length; t += check.touch_m) {
    d = distance.distance(origin + t * direction);
    if (d < nearest) {
      nearest = d;
      crossing_t = t;
    } else if (d > nearest + check.touch_m) {
      return length - crossing_t;
    }
  }
  return 0.0;
}

double through_wall_share(const std::vector<BeamRay>& beams, const Pose2& pose,
                          const NearestWallDistance& distance, const FreeSpaceCheck& check) {
  if (beams.empty()) return 0.0;
  size_t crossed = 0;
  for (const BeamRay& beam : beams) crossed += crosses_wall(beam, pose, distance, check) ? 1 : 0;
  return static_cast<double>(crossed) / static_cast<double>(beams.size());
}

}  // namespace psoloc
