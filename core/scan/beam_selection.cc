#include "core/scan/beam_selection.h"

#include <algorithm>
#include <cmath>

namespace psoloc {
namespace {

// Calls visit(i) for each reading of `laser` that `selection` keeps, before its
// range is looked at.
template <typename Visit>
void for_each_selected(const Laser& laser, const BeamSelection& selection, Visit visit) {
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
  for (size_t i = first; i < first + count; i += stride) visit(i);
}

// Reading i of `laser` as a ray `range` long, in the robot frame.
BeamRay ray_of(const Laser& laser, size_t i, double range) {
  const double a = laser.beam_angle(i);
  const Eigen::Vector2d in_robot =
      laser.mount * Eigen::Vector2d(range * std::cos(a), range * std::sin(a));
  return {Eigen::Vector2f(static_cast<float>(laser.mount.x), static_cast<float>(laser.mount.y)),
          in_robot.cast<float>()};
}

}  // namespace

std::vector<BeamRay> select_beams(const Scan& scan, const BeamSelection& selection) {
  std::vector<BeamRay> beams;
  for (const Laser& laser : scan.lasers) {
    for_each_selected(laser, selection, [&](size_t i) {
      if (!laser.is_return(i)) return;
      const double r = laser.ranges_m[i];
      if (selection.max_usable_range_m > 0.0 && r >= selection.max_usable_range_m) return;
      beams.push_back(ray_of(laser, i, r));
    });
  }
  return beams;
}

std::vector<BeamRay> select_free_rays(const Scan& scan, const BeamSelection& selection) {
  std::vector<BeamRay> rays;
  for (const Laser& laser : scan.lasers) {
    double usable = laser.range_max_m;
    if (selection.max_usable_range_m > 0.0) usable = std::min(usable, selection.max_usable_range_m);
    for_each_selected(laser, selection, [&](size_t i) {
      const float r = laser.ranges_m[i];
      // A return beyond the usable range, or none within range_max (+inf: REP 117's
      // "nothing within range"). Not NaN, -inf or a reading below range_min: those
      // say nothing of how far the beam went.
      const bool free = laser.is_return(i) ? r >= usable : r >= laser.range_max_m && !std::isnan(r);
      if (free) rays.push_back(ray_of(laser, i, usable));
    });
  }
  return rays;
}

std::vector<Eigen::Vector2f> select_wall_points(const Scan& scan, const BeamSelection& selection) {
  const std::vector<BeamRay> beams = select_beams(scan, selection);
  std::vector<Eigen::Vector2f> points;
  points.reserve(beams.size());
  for (const BeamRay& beam : beams) points.push_back(beam.end);
  return points;
}

}  // namespace psoloc
