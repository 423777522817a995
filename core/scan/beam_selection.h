#pragma once

// Beam selection: which readings of a scan become wall points for the fitness.

#include <Eigen/Core>
#include <vector>

#include "core/scan/scan.h"

namespace psoloc {

struct BeamSelection {
  // Keep only the central k beams of each laser (0 = all). The paper limits
  // Pepper's 15 segments to the central 11, a 44 deg FOV (section 3.3).
  int central_beams = 0;
  // Readings at or beyond this are not used (the paper: 3.5 m). 0 = no limit.
  double max_usable_range_m = 0.0;
  // Subsample each laser evenly to at most this many beams (0 = no limit), for
  // dense scanners with 180 to 1080 beams.
  int max_beams_per_laser = 0;

  bool operator==(const BeamSelection&) const = default;
};

// The selected returns of a scan as points in the robot frame (m). No-return
// readings (see Laser::is_return) are dropped, never used as wall points.
// One selected reading as a ray in the robot frame: from its laser's origin to the
// wall point it measured.
struct BeamRay {
  Eigen::Vector2f origin;
  Eigen::Vector2f end;
};
std::vector<BeamRay> select_beams(const Scan& scan, const BeamSelection& selection);
// The selected readings that saw no wall within their usable range (no return, or
// a return beyond max_usable_range_m), as rays to that range: whatever the map
// puts on such a ray short of its end, the beam passed. A place whose map does is
// contradicted by the scan as much as by a reading that ends behind a wall.
std::vector<BeamRay> select_free_rays(const Scan& scan, const BeamSelection& selection);

// The rays' ends: the wall points the fitness scores.
std::vector<Eigen::Vector2f> select_wall_points(const Scan& scan, const BeamSelection& selection);

}  // namespace psoloc
