#include "core/scan/beam_selection.h"

#include <algorithm>
#include <cmath>

namespace psoloc {

std::vector<BeamRay> select_beams(const Scan& scan, const BeamSelection& selection) {
  std::vector<BeamRay> beams;
  for (const Laser& laser : scan.lasers) {
    const Eigen::Vector2f origin(static_cast<float>(laser.mount.x),
                                 static_cast<float>(laser.mount.y));
    const size_t n = laser.ranges_m.size();
    // Central k beams: the paper's "active segments" around the laser's axis.
    size_t first = 0;
    size_t count = n;
    if (selection.central_beams > 0 && static_cast<size_t>(selection.central_beams) < n) {
      count = static_cast<size_t>(selection.central_beams);
      first = (n - count) / 2;
    }
    // Even subsampling keeps the angular spread of a dense scanner.
    size_t stride = 1;
    if (selection.max_beams_per_laser > 0 &&
        count > static_cast<size_t>(selection.max_beams_per_laser)) {
      const size_t max_beams = static_cast<size_t>(selection.max_beams_per_laser);
      stride = (count + max_beams - 1) / max_beams;
    }
    for (size_t i = first; i < first + count; i += stride) {
      if (!laser.is_return(i)) continue;
      const double r = laser.ranges_m[i];
      if (selection.max_usable_range_m > 0.0 && r >= selection.max_usable_range_m) continue;
      const double a = laser.beam_angle(i);
      const Eigen::Vector2d in_robot =
          laser.mount * Eigen::Vector2d(r * std::cos(a), r * std::sin(a));
      beams.push_back({origin, in_robot.cast<float>()});
    }
  }
  return beams;
}

std::vector<Eigen::Vector2f> select_wall_points(const Scan& scan, const BeamSelection& selection) {
  const std::vector<BeamRay> beams = select_beams(scan, selection);
  std::vector<Eigen::Vector2f> points;
  points.reserve(beams.size());
  for (const BeamRay& beam : beams) points.push_back(beam.end);
  return points;
}

}  // namespace psoloc
