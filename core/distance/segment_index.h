#pragma once

// SegmentIndex: exact nearest-segment distance queries through a uniform bucket
// grid. Points are stored as zero-length segments, so the same index serves walls
// and occupied grid cells. A segment may instead stand for its n + 1 equidistant
// points (Eq. 2): the nearest of them is found in O(1) by rounding the projection
// parameter to a multiple of 1/n, so Eq. (2) costs no more than exact walls.
//
// Every bucket keeps a precomputed candidate list: with c its centre, R its
// half-diagonal and d_c the distance from c to the nearest segment, the nearest
// segment of any point q in the bucket is within d_c + 2R of c (triangle
// inequality), so only segments within that radius are candidates. A query inside
// the covered box is then one scan of a short list; a query outside it falls back
// to an exact ring search over the buckets. Both are exact, not approximate.

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/map/segment.h"

namespace psoloc {

class SegmentIndex {
 public:
  // Covers the segments' bounds united with [query_lo, query_hi]. segments must be
  // non-empty with finite coordinates (checked by the callers' map validation).
  // point_intervals: empty (every segment is a continuous wall) or one entry per
  // segment, n > 0 meaning "the n + 1 points a + k/n (b - a), k = 0..n".
  SegmentIndex(const std::vector<Segment>& segments, const Eigen::Vector2d& query_lo,
               const Eigen::Vector2d& query_hi, const std::vector<int>& point_intervals = {});

  // Distance (m) from p to the nearest segment. Exact.
  double distance(const Eigen::Vector2d& p) const;

  size_t segment_count() const { return prims_.size(); }
  double bucket_size_m() const { return cell_m_; }
  size_t candidate_count() const { return cand_items_.size(); }

 private:
  struct Prim {  // a + t * d, t in [0, 1]; inv_len2 = 0 for a point
    double ax, ay, dx, dy, inv_len2;
    double intervals;  // 0: continuous; n: only t = k / n
  };
  static double squared_distance(const Prim& s, double px, double py) {
    double t = ((px - s.ax) * s.dx + (py - s.ay) * s.dy) * s.inv_len2;
    t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
    if (s.intervals > 0.0) t = std::floor(t * s.intervals + 0.5) / s.intervals;
    const double ex = px - s.ax - t * s.dx;
    const double ey = py - s.ay - t * s.dy;
    return ex * ex + ey * ey;
  }
  // Exact nearest distance by searching the buckets' segment lists ring by ring
  // around p's bucket, until the unvisited buckets are provably farther.
  double ring_search(double px, double py) const;
  // Calls visit(segment id) (possibly repeatedly) for at least every segment that
  // touches a bucket within `radius` of p.
  template <typename Visit>
  void for_each_within(double px, double py, double radius, Visit&& visit) const;
  // Visits the bucket columns/rows of ring k around (cx, cy).
  template <typename Visit>
  void visit_ring(int cx, int cy, int k, Visit&& visit) const;
  double column_gap(double px, int col) const;
  double row_gap(double py, int row) const;

  std::vector<Prim> prims_;
  double x0_ = 0.0, y0_ = 0.0;  // lower-left corner of bucket (0, 0), m
  double cell_m_ = 1.0;
  double inv_cell_ = 1.0;
  int nx_ = 1, ny_ = 1;
  std::vector<uint32_t> bucket_start_, bucket_items_;  // segments touching each bucket (CSR)
  std::vector<uint32_t> cand_start_, cand_items_;      // candidate list of each bucket (CSR)
};

}  // namespace psoloc
