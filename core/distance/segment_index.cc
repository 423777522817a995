#include "core/distance/segment_index.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace psoloc {
namespace {

constexpr double kMaxBuckets = 2.0e6;  // memory cap of the bucket grid
constexpr double kMinBucketM = 1.0e-3;
// Few long walls (a room) would give metre-sized buckets with every wall a candidate.
constexpr double kMaxBucketM = 0.25;  // below this the float maps are the limit anyway

}  // namespace

SegmentIndex::SegmentIndex(const std::vector<Segment>& segments, const Eigen::Vector2d& query_lo,
                           const Eigen::Vector2d& query_hi,
                           const std::vector<int>& point_intervals) {
  assert(point_intervals.empty() || point_intervals.size() == segments.size());
  Eigen::Vector2d lo = query_lo;
  Eigen::Vector2d hi = query_hi;
  for (size_t i = 0; i < segments.size(); ++i) {
    const Segment& s = segments[i];
    lo = lo.cwiseMin(s.a).cwiseMin(s.b);
    hi = hi.cwiseMax(s.a).cwiseMax(s.b);
    const Eigen::Vector2d d = s.b - s.a;
    const double len2 = d.squaredNorm();
    const double intervals = point_intervals.empty() ? 0.0 : point_intervals[i];
    prims_.push_back({s.a.x(), s.a.y(), d.x(), d.y(), len2 > 0.0 ? 1.0 / len2 : 0.0, intervals});
  }
  // About four buckets per segment, within the memory cap: small buckets keep the
  // candidate lists short (see bench_distance.cc).
  const Eigen::Vector2d extent = (hi - lo).cwiseMax(kMinBucketM);
  const double area = extent.prod();
  cell_m_ = 0.5 * std::sqrt(area / static_cast<double>(std::max<size_t>(segments.size(), 1)));
  cell_m_ = std::min(cell_m_, kMaxBucketM);
  cell_m_ = std::max({cell_m_, std::sqrt(area / kMaxBuckets), kMinBucketM});
  inv_cell_ = 1.0 / cell_m_;
  x0_ = lo.x() - 0.5 * cell_m_;
  y0_ = lo.y() - 0.5 * cell_m_;
  nx_ = static_cast<int>(std::ceil(extent.x() * inv_cell_)) + 1;
  ny_ = static_cast<int>(std::ceil(extent.y() * inv_cell_)) + 1;
  const size_t buckets = static_cast<size_t>(nx_) * static_cast<size_t>(ny_);

  // Register each segment in every bucket its pieces' boxes touch (pieces <= one
  // bucket long), a conservative cover of the buckets it passes through.
  std::vector<std::vector<uint32_t>> lists(buckets);
  for (uint32_t id = 0; id < prims_.size(); ++id) {
    const Segment& s = segments[id];
    const int pieces = std::max(1, static_cast<int>(std::ceil(s.length() * inv_cell_)));
    for (int piece = 0; piece < pieces; ++piece) {
      const Eigen::Vector2d p0 = s.a + (s.b - s.a) * (static_cast<double>(piece) / pieces);
      const Eigen::Vector2d p1 = s.a + (s.b - s.a) * (static_cast<double>(piece + 1) / pieces);
      const auto cell = [&](double v, double v0, int n) {
        return std::clamp(static_cast<int>(std::floor((v - v0) * inv_cell_)), 0, n - 1);
      };
      const int i0 = cell(std::min(p0.x(), p1.x()), x0_, nx_);
      const int i1 = cell(std::max(p0.x(), p1.x()), x0_, nx_);
      const int j0 = cell(std::min(p0.y(), p1.y()), y0_, ny_);
      const int j1 = cell(std::max(p0.y(), p1.y()), y0_, ny_);
      for (int j = j0; j <= j1; ++j) {
        for (int i = i0; i <= i1; ++i) {
          const int b = j * nx_ + i;
          auto& list = lists[static_cast<size_t>(b)];
          if (!list.empty() && list.back() == id) continue;
          list.push_back(id);
        }
      }
    }
  }
  bucket_start_.assign(buckets + 1, 0);
  for (size_t b = 0; b < buckets; ++b) {
    bucket_start_[b + 1] = bucket_start_[b] + static_cast<uint32_t>(lists[b].size());
  }
  bucket_items_.reserve(bucket_start_.back());
  for (auto& list : lists) bucket_items_.insert(bucket_items_.end(), list.begin(), list.end());
  lists.clear();

  // Candidate lists (see the header for why they are exact).
  const double half_diagonal = 0.5 * std::sqrt(2.0) * cell_m_;
  std::vector<uint32_t> stamp(prims_.size(), UINT32_MAX);
  cand_start_.assign(buckets + 1, 0);
  for (int j = 0; j < ny_; ++j) {
    for (int i = 0; i < nx_; ++i) {
      const uint32_t b = static_cast<uint32_t>(j * nx_ + i);
      const double cx = x0_ + (i + 0.5) * cell_m_;
      const double cy = y0_ + (j + 0.5) * cell_m_;
      const double radius = ring_search(cx, cy) + 2.0 * half_diagonal;
      // Slack for rounding: a spare candidate costs nothing, a missing one is a bug.
      const double radius2 = radius * radius * (1.0 + 1e-12) + 1e-18;
      for_each_within(cx, cy, radius, [&](uint32_t id) {
        if (stamp[id] == b) return;
        stamp[id] = b;
        if (squared_distance(prims_[id], cx, cy) <= radius2) cand_items_.push_back(id);
      });
      cand_start_[b + 1] = static_cast<uint32_t>(cand_items_.size());
    }
  }
  cand_items_.shrink_to_fit();
}

double SegmentIndex::column_gap(double px, int col) const {
  const double left = x0_ + col * cell_m_;
  return std::max({0.0, left - px, px - (left + cell_m_)});
}

double SegmentIndex::row_gap(double py, int row) const {
  const double bottom = y0_ + row * cell_m_;
  return std::max({0.0, bottom - py, py - (bottom + cell_m_)});
}

template <typename Visit>
void SegmentIndex::visit_ring(int cx, int cy, int k, Visit&& visit) const {
  const auto visit_bucket = [&](int i, int j) {
    const size_t b = static_cast<size_t>(j) * static_cast<size_t>(nx_) + static_cast<size_t>(i);
    for (uint32_t n = bucket_start_[b]; n < bucket_start_[b + 1]; ++n) visit(bucket_items_[n]);
  };
  const int i_lo = std::max(cx - k, 0);
  const int i_hi = std::min(cx + k, nx_ - 1);
  for (int j = std::max(cy - k, 0); j <= std::min(cy + k, ny_ - 1); ++j) {
    if (j == cy - k || j == cy + k) {
      for (int i = i_lo; i <= i_hi; ++i) visit_bucket(i, j);
    } else {
      if (cx - k >= 0) visit_bucket(cx - k, j);
      if (k > 0 && cx + k < nx_) visit_bucket(cx + k, j);
    }
  }
}

// Visits rings until every unvisited bucket is provably farther than `radius`.
template <typename Visit>
void SegmentIndex::for_each_within(double px, double py, double radius, Visit&& visit) const {
  const double gx = std::clamp(std::floor((px - x0_) * inv_cell_), 0.0, nx_ - 1.0);
  const double gy = std::clamp(std::floor((py - y0_) * inv_cell_), 0.0, ny_ - 1.0);
  const int cx = std::isnan(gx) ? 0 : static_cast<int>(gx);
  const int cy = std::isnan(gy) ? 0 : static_cast<int>(gy);
  const int k_max = std::max({cx, nx_ - 1 - cx, cy, ny_ - 1 - cy});
  const double inf = std::numeric_limits<double>::infinity();
  for (int k = 0; k <= k_max; ++k) {
    visit_ring(cx, cy, k, visit);
    // Every unvisited bucket is beyond column cx +- (k+1) or row cy +- (k+1).
    double bound = inf;
    if (cx + k + 1 < nx_) bound = std::min(bound, column_gap(px, cx + k + 1));
    if (cx - k - 1 >= 0) bound = std::min(bound, column_gap(px, cx - k - 1));
    if (cy + k + 1 < ny_) bound = std::min(bound, row_gap(py, cy + k + 1));
    if (cy - k - 1 >= 0) bound = std::min(bound, row_gap(py, cy - k - 1));
    if (bound > radius) return;
  }
}

double SegmentIndex::ring_search(double px, double py) const {
  const double gx = std::clamp(std::floor((px - x0_) * inv_cell_), 0.0, nx_ - 1.0);
  const double gy = std::clamp(std::floor((py - y0_) * inv_cell_), 0.0, ny_ - 1.0);
  const int cx = std::isnan(gx) ? 0 : static_cast<int>(gx);
  const int cy = std::isnan(gy) ? 0 : static_cast<int>(gy);
  const int k_max = std::max({cx, nx_ - 1 - cx, cy, ny_ - 1 - cy});
  const double inf = std::numeric_limits<double>::infinity();
  double best2 = inf;
  for (int k = 0; k <= k_max; ++k) {
    visit_ring(cx, cy, k,
               [&](uint32_t id) { best2 = std::min(best2, squared_distance(prims_[id], px, py)); });
    double bound = inf;
    if (cx + k + 1 < nx_) bound = std::min(bound, column_gap(px, cx + k + 1));
    if (cx - k - 1 >= 0) bound = std::min(bound, column_gap(px, cx - k - 1));
    if (cy + k + 1 < ny_) bound = std::min(bound, row_gap(py, cy + k + 1));
    if (cy - k - 1 >= 0) bound = std::min(bound, row_gap(py, cy - k - 1));
    if (bound * bound >= best2) break;
  }
  return std::sqrt(best2);
}

double SegmentIndex::distance(const Eigen::Vector2d& p) const {
  const double fx = std::floor((p.x() - x0_) * inv_cell_);
  const double fy = std::floor((p.y() - y0_) * inv_cell_);
  if (fx >= 0.0 && fx < nx_ && fy >= 0.0 && fy < ny_) {
    const size_t b = static_cast<size_t>(fy) * static_cast<size_t>(nx_) + static_cast<size_t>(fx);
    double best2 = std::numeric_limits<double>::infinity();
    for (uint32_t n = cand_start_[b]; n < cand_start_[b + 1]; ++n) {
      best2 = std::min(best2, squared_distance(prims_[cand_items_[n]], p.x(), p.y()));
    }
    return std::sqrt(best2);
  }
  return ring_search(p.x(), p.y());  // outside the covered box (or NaN): still exact
}

}  // namespace psoloc
