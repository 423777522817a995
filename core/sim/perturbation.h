#pragma once

// The paper's uniform random perturbations (section 3.2): workspace corners,
// Eq. (4), model the mapping error (ORB-SLAM2 + RANSAC); LIDAR measurements,
// Eq. (5), model the sensor error. rand(2,1) is uniform in [-1, 1] per component.

#include <Eigen/Core>

#include "core/common/random.h"
#include "core/map/wall_map.h"
#include "core/scan/scan.h"

namespace psoloc {

// Eq. (4): v_pc = v_c + v_c .* pcc .* rand(2,1) / 100, per corner, applied to every
// polygon corner and both ends of every free-standing wall. Note the error is
// proportional to the coordinate itself, so it grows with distance from the map
// origin, exactly as the equation reads. Shared corners move together: walls stay
// joined.
WallMap perturb_corners(const WallMap& map, double pcc_percent, Rng& rng);

// Eq. (4)/(5) for a single point: v + v .* pc .* rand(2,1) / 100.
Eigen::Vector2d perturb_point(const Eigen::Vector2d& v, double pc_percent, Rng& rng);

enum class LidarPerturbation {
  // Eq. (5) as written: the beam endpoint v_L = r (cos a, sin a) in the laser frame
  // is perturbed per component; the reading becomes |v_pL|. A scan stores one range
  // per fixed beam angle, so the endpoint's angular shift is dropped. |v_pL| / r
  // stays within [1 - pcL/100, 1 + pcL/100].
  kCartesianEndpoint,
  // The range alone: r (1 + pcL * u / 100), u uniform in [-1, 1].
  kRange,
};

// Perturbs every return of every laser in place. No-return readings stay no
// return; a reading pushed to or beyond range_max becomes no return (a real sensor
// reports nothing there), and one pushed below range_min likewise.
void perturb_scan(Scan& scan, double pcl_percent, LidarPerturbation mode, Rng& rng);

}  // namespace psoloc
