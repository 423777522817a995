#include "core/map/segment.h"

namespace psoloc {

double distance_to_segment(const Eigen::Vector2d& p, const Segment& segment) {
  const Eigen::Vector2d ab = segment.b - segment.a;
  const Eigen::Vector2d ap = p - segment.a;
  const double len2 = ab.squaredNorm();
  if (len2 <= 0.0) return ap.norm();  // degenerate segment: a point
  double t = ap.dot(ab) / len2;
  t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
  return (ap - t * ab).norm();
}

}  // namespace psoloc
