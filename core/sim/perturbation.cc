#include "core/sim/perturbation.h"

#include <cmath>

namespace psoloc {

Eigen::Vector2d perturb_point(const Eigen::Vector2d& v, double pc_percent, Rng& rng) {
  const double ux = rng.uniform(-1.0, 1.0);
  const double uy = rng.uniform(-1.0, 1.0);
  return {v.x() + v.x() * pc_percent * ux / 100.0, v.y() + v.y() * pc_percent * uy / 100.0};
}

WallMap perturb_corners(const WallMap& map, double pcc_percent, Rng& rng) {
  WallMap out = map;
  for (Polygon& polygon : out.polygons) {
    for (Eigen::Vector2d& corner : polygon) corner = perturb_point(corner, pcc_percent, rng);
  }
  for (Segment& segment : out.segments) {
    segment.a = perturb_point(segment.a, pcc_percent, rng);
    segment.b = perturb_point(segment.b, pcc_percent, rng);
  }
  return out;
}

void perturb_scan(Scan& scan, double pcl_percent, LidarPerturbation mode, Rng& rng) {
  for (Laser& laser : scan.lasers) {
    for (size_t i = 0; i < laser.ranges_m.size(); ++i) {
      if (!laser.is_return(i)) continue;
      const double r = laser.ranges_m[i];
      double perturbed = r;
      if (mode == LidarPerturbation::kRange) {
        perturbed = r * (1.0 + pcl_percent * rng.uniform(-1.0, 1.0) / 100.0);
      } else {
        const double a = laser.beam_angle(i);
        perturbed = perturb_point({r * std::cos(a), r * std::sin(a)}, pcl_percent, rng).norm();
      }
      if (!(perturbed >= laser.range_min_m) || perturbed >= laser.range_max_m) {
        perturbed = laser.range_max_m;
      }
      laser.ranges_m[i] = static_cast<float>(perturbed);
    }
  }
}

}  // namespace psoloc
