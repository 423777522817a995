#include "core/localize/free_space_check.h"

namespace psoloc {

double through_wall_share(const std::vector<BeamRay>& beams, const Pose2& pose,
                          const NearestWallDistance& distance, const FreeSpaceCheck& check) {
  if (beams.empty()) return 0.0;
  size_t crossed = 0;
  for (const BeamRay& beam : beams) {
    const Eigen::Vector2d origin = pose * beam.origin.cast<double>();
    const Eigen::Vector2d end = pose * beam.end.cast<double>();
    const double length = (end - origin).norm();
    if (length <= check.end_margin_m) continue;
    const Eigen::Vector2d direction = (end - origin) / length;
    // Sphere tracing: no wall is nearer than the distance, so a step of it never
    // jumps over one, and every step is at least touch_m.
    for (double t = check.touch_m; t < length - check.end_margin_m;) {
      const double d = distance.distance(origin + t * direction);
      if (d < check.touch_m) {
        ++crossed;
        break;
      }
      t += d;
    }
  }
  return static_cast<double>(crossed) / static_cast<double>(beams.size());
}

}  // namespace psoloc
