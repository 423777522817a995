#include "core/distance/distance_field.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/distance/euclidean_distance_transform.h"
#include "core/distance/fast_sincos.h"
#include "core/distance/segment_index.h"

namespace psoloc {
namespace {

// Nodes from lo - margin to hi + margin, margin rounded up to whole nodes so that
// node 0 + k * resolution lands on lo (and on cell centres of a same-resolution grid).
struct Span1d {
  double origin = 0.0;
  double count = 0.0;  // as double so an overflow is caught before any cast
};

Span1d node_span(double lo, double hi, double resolution, double margin) {
  const double margin_nodes = std::ceil(margin / resolution - 1e-9);
  const double inner = std::ceil((hi - lo) / resolution - 1e-9);
  Span1d span;
  span.origin = lo - margin_nodes * resolution;
  span.count = std::max(inner + 1.0 + 2.0 * margin_nodes, 2.0);
  return span;
}

}  // namespace

Result<DistanceField> DistanceField::build(const Map& map, const DistanceConfig& config,
                                           size_t max_nodes, size_t max_paired_nodes) {
  const double res = config.field_resolution_m;
  if (!(std::isfinite(res) && res > 0.0)) {
    return make_error("field_resolution_m: must be a finite number > 0, is " + std::to_string(res));
  }
  if (!(std::isfinite(config.field_margin_m) && config.field_margin_m >= 0.0)) {
    return make_error("field_margin_m: must be a finite number >= 0, is " +
                      std::to_string(config.field_margin_m));
  }
  if (Status status = validate(map); !status.ok()) return make_error("map: " + status.error());

  // Bounds of the walls in the field frame.
  Eigen::Vector2d lo;
  Eigen::Vector2d hi;
  const auto* grid = std::get_if<OccupancyGrid>(&map);
  if (grid != nullptr) {
    const double r = grid->resolution_m;
    lo = Eigen::Vector2d(0.5 * r, 0.5 * r);
    hi = Eigen::Vector2d((grid->width - 0.5) * r, (grid->height - 0.5) * r);
  } else {
    std::tie(lo, hi) = std::get<WallMap>(map).bounds();
  }
  const Span1d sx = node_span(lo.x(), hi.x(), res, config.field_margin_m);
  const Span1d sy = node_span(lo.y(), hi.y(), res, config.field_margin_m);
  if (sx.count * sy.count > static_cast<double>(max_nodes)) {
    return make_error("field_resolution_m: a distance field of " + std::to_string(res) +
                      " m over this map needs " + std::to_string(sx.count) + " x " +
                      std::to_string(sy.count) + " nodes, more than the cap of " +
                      std::to_string(max_nodes) +
                      "; use a coarser field_resolution_m or a smaller field_margin_m");
  }

  DistanceField field;
  field.width_ = static_cast<int>(sx.count);
  field.height_ = static_cast<int>(sy.count);
  field.resolution_ = res;
  field.x0_ = sx.origin;
  field.y0_ = sy.origin;
  field.values_.resize(static_cast<size_t>(field.width_) * static_cast<size_t>(field.height_));

  if (grid != nullptr) {
    std::vector<uint8_t> occupied(grid->cells.size(), 0);
    bool any = false;
    for (int row = 0; row < grid->height; ++row) {
      for (int col = 0; col < grid->width; ++col) {
        if (grid->is_occupied(col, row)) {
          occupied[static_cast<size_t>(row) * static_cast<size_t>(grid->width) +
                   static_cast<size_t>(col)] = 1;
          any = true;
        }
      }
    }
    if (!any) return make_error("map: the occupancy grid has no occupied cell (no walls)");
    const double r = grid->resolution_m;
    euclidean_distance_transform(occupied, Lattice1d{0.5 * r, r, grid->width},
                                 Lattice1d{0.5 * r, r, grid->height},
                                 Lattice1d{field.x0_, res, field.width_},
                                 Lattice1d{field.y0_, res, field.height_}, field.values_);
    if (grid->origin.theta != 0.0) {
      field.rotated_ = true;
      field.frame_x_ = static_cast<float>(grid->origin.x);
      field.frame_y_ = static_cast<float>(grid->origin.y);
      field.cos_ = static_cast<float>(std::cos(grid->origin.theta));
      field.sin_ = static_cast<float>(std::sin(grid->origin.theta));
    } else {
      // Pure translation: fold it into the lattice origin.
      field.x0_ += grid->origin.x;
      field.y0_ += grid->origin.y;
    }
  } else {
    // Exact point-to-segment distance at every node.
    const SegmentIndex index(std::get<WallMap>(map).walls(), field.node_position(0, 0),
                             field.node_position(field.width_ - 1, field.height_ - 1));
    for (int j = 0; j < field.height_; ++j) {
      for (int i = 0; i < field.width_; ++i) {
        field.values_[static_cast<size_t>(j) * static_cast<size_t>(field.width_) +
                      static_cast<size_t>(i)] =
            static_cast<float>(index.distance(field.node_position(i, j)));
      }
    }
  }
  field.paired_ = field.values_.size() <= std::min(max_paired_nodes, kMaxPairedNodes);
  field.rebuild_kernel();
  return field;
}

void DistanceField::rebuild_kernel() {
  kernel_.values = values_.data();
  kernel_.width = width_;
  kernel_.height = height_;
  kernel_.x0 = static_cast<float>(x0_);
  kernel_.y0 = static_cast<float>(y0_);
  kernel_.inv_res = static_cast<float>(1.0 / resolution_);
  kernel_.res = static_cast<float>(resolution_);
  kernel_.max_fx = static_cast<float>(width_ - 1);
  kernel_.max_fy = static_cast<float>(height_ - 1);
  kernel_.hi_fx = std::nextafter(kernel_.max_fx, 0.0f);
  kernel_.hi_fy = std::nextafter(kernel_.max_fy, 0.0f);
}

DistanceField& DistanceField::operator=(const DistanceField& other) {
  if (this == &other) return *this;
  values_ = other.values_;
  width_ = other.width_;
  height_ = other.height_;
  x0_ = other.x0_;
  y0_ = other.y0_;
  resolution_ = other.resolution_;
  rotated_ = other.rotated_;
  paired_ = other.paired_;
  frame_x_ = other.frame_x_;
  frame_y_ = other.frame_y_;
  cos_ = other.cos_;
  sin_ = other.sin_;
  rebuild_kernel();
  return *this;
}

DistanceField& DistanceField::operator=(DistanceField&& other) noexcept {
  if (this == &other) return *this;
  values_ = std::move(other.values_);
  width_ = other.width_;
  height_ = other.height_;
  x0_ = other.x0_;
  y0_ = other.y0_;
  resolution_ = other.resolution_;
  rotated_ = other.rotated_;
  paired_ = other.paired_;
  frame_x_ = other.frame_x_;
  frame_y_ = other.frame_y_;
  cos_ = other.cos_;
  sin_ = other.sin_;
  rebuild_kernel();
  other.rebuild_kernel();
  return *this;
}

void DistanceField::distances(std::span<const Eigen::Vector2f> points, std::span<float> out) const {
  const size_t n = points.size() < out.size() ? points.size() : out.size();
  const Kernel kernel = kernel_;  // locals: see Kernel
  const Eigen::Vector2f* in = points.data();
  float* result = out.data();
  if (!rotated_) {
    for (size_t i = 0; i < n; ++i) result[i] = kernel(in[i].x(), in[i].y());
  } else {
    const float c = cos_;
    const float s = sin_;
    const float tx = frame_x_;
    const float ty = frame_y_;
    for (size_t i = 0; i < n; ++i) {
      const float dx = in[i].x() - tx;
      const float dy = in[i].y() - ty;
      result[i] = kernel(c * dx + s * dy, c * dy - s * dx);
    }
  }
}

DistanceField::BlockedPoints DistanceField::block_points(std::span<const Eigen::Vector2f> points) {
  BlockedPoints blocked;
  blocked.count = points.size();
  const size_t padded = (points.size() + kBlock - 1) / kBlock * kBlock;
  blocked.xs.assign(padded, 0.0f);
  blocked.ys.assign(padded, 0.0f);
  for (size_t i = 0; i < points.size(); ++i) {
    blocked.xs[i] = points[i].x();
    blocked.ys[i] = points[i].y();
  }
  return blocked;
}

double DistanceField::transformed_sum(double pose_x, double pose_y, double pose_theta,
                                      const BlockedPoints& points, float cap) const {
  return paired_ ? transformed_sum_impl<true>(pose_x, pose_y, pose_theta, points, cap)
                 : transformed_sum_impl<false>(pose_x, pose_y, pose_theta, points, cap);
}

template <bool kPaired>
double DistanceField::transformed_sum_impl(double pose_x, double pose_y, double pose_theta,
                                           const BlockedPoints& points, float cap) const {
  const Kernel k = kernel_;
  // Pose in the field frame, then folded with the grid scale: g = a + R p / res.
  double fx0 = pose_x, fy0 = pose_y, ftheta = pose_theta;
  if (rotated_) {
    const double dx = pose_x - frame_x_, dy = pose_y - frame_y_;
    fx0 = cos_ * dx + sin_ * dy;
    fy0 = cos_ * dy - sin_ * dx;
    ftheta = pose_theta - std::atan2(static_cast<double>(sin_), static_cast<double>(cos_));
  }
  const SinCos sc = fast_sincos(ftheta);
  const float c = static_cast<float>(sc.cos) * k.inv_res;
  const float s = static_cast<float>(sc.sin) * k.inv_res;
  const float ax = (static_cast<float>(fx0) - k.x0) * k.inv_res;
  const float ay = (static_cast<float>(fy0) - k.y0) * k.inv_res;

  // Four lanes at a time with GCC/Clang vector extensions (SSE2 on x86-64, NEON on
  // ARM); only the corner loads per point are scalar.
  using V4 = float __attribute__((vector_size(16)));
  using I4 = int __attribute__((vector_size(16)));
  const V4 vc = {c, c, c, c}, vs = {s, s, s, s}, vax = {ax, ax, ax, ax}, vay = {ay, ay, ay, ay};
  const V4 zero = {0, 0, 0, 0}, vhx = {k.hi_fx, k.hi_fx, k.hi_fx, k.hi_fx},
           vhy = {k.hi_fy, k.hi_fy, k.hi_fy, k.hi_fy};
  const V4 vres = {k.res, k.res, k.res, k.res}, vcap = {cap, cap, cap, cap};
  const float row = static_cast<float>(k.width);
  const V4 vrow = {row, row, row, row};
  using D2 = double __attribute__((vector_size(16)));
  static_assert(kBlock == 4);
  V4 acc = {0, 0, 0, 0};
  for (size_t start = 0; start < points.count; start += 4) {
    V4 px, py;
    __builtin_memcpy(&px, points.xs.data() + start, sizeof(V4));
    __builtin_memcpy(&py, points.ys.data() + start, sizeof(V4));
    const V4 gx = vax + vc * px - vs * py;
    const V4 gy = vay + vs * px + vc * py;
    V4 cx = gx > zero ? gx : zero;
    V4 cy = gy > zero ? gy : zero;
    cx = cx < vhx ? cx : vhx;
    cy = cy < vhy ? cy : vhy;
    const V4 fix = __builtin_convertvector(__builtin_convertvector(cx, I4), V4);
    const V4 fiy = __builtin_convertvector(__builtin_convertvector(cy, I4), V4);
    const V4 tx = cx - fix;
    const V4 ty = cy - fiy;
    V4 v00, v10, v01, v11;  // the cell's corners (i, j), (i + 1, j), (i, j + 1), ...
    if constexpr (kPaired) {
      // Corners (i, j), (i + 1, j) and (i, j + 1), (i + 1, j + 1) are adjacent
      // floats: two 8-byte loads per point, paired into vectors, then shuffled
      // into one vector per corner. The node index in float is exact (< 2^24).
      const I4 node = __builtin_convertvector(fiy * vrow + fix, I4);
      double b0, b1, b2, b3, t0, t1, t2, t3;
      const float* v0 = k.values + node[0];
      const float* v1 = k.values + node[1];
      const float* v2 = k.values + node[2];
      const float* v3 = k.values + node[3];
      __builtin_memcpy(&b0, v0, sizeof(double));
      __builtin_memcpy(&b1, v1, sizeof(double));
      __builtin_memcpy(&b2, v2, sizeof(double));
      __builtin_memcpy(&b3, v3, sizeof(double));
      __builtin_memcpy(&t0, v0 + k.width, sizeof(double));
      __builtin_memcpy(&t1, v1 + k.width, sizeof(double));
      __builtin_memcpy(&t2, v2 + k.width, sizeof(double));
      __builtin_memcpy(&t3, v3 + k.width, sizeof(double));
      const D2 b01 = {b0, b1}, b23 = {b2, b3}, t01 = {t0, t1}, t23 = {t2, t3};
      V4 rb01, rb23, rt01, rt23;  // the same bits as four floats
      __builtin_memcpy(&rb01, &b01, sizeof(V4));
      __builtin_memcpy(&rb23, &b23, sizeof(V4));
      __builtin_memcpy(&rt01, &t01, sizeof(V4));
      __builtin_memcpy(&rt23, &t23, sizeof(V4));
      v00 = __builtin_shufflevector(rb01, rb23, 0, 2, 4, 6);
      v10 = __builtin_shufflevector(rb01, rb23, 1, 3, 5, 7);
      v01 = __builtin_shufflevector(rt01, rt23, 0, 2, 4, 6);
      v11 = __builtin_shufflevector(rt01, rt23, 1, 3, 5, 7);
    } else {
      // The gathers go through memory: inserting lanes one by one costs more.
      const I4 ix = __builtin_convertvector(fix, I4);
      const I4 iy = __builtin_convertvector(fiy, I4);
      alignas(16) int cols[4], rows[4];
      alignas(16) float g00[4], g10[4], g01[4], g11[4];
      __builtin_memcpy(cols, &ix, sizeof(cols));
      __builtin_memcpy(rows, &iy, sizeof(rows));
      for (int j = 0; j < 4; ++j) {
        const float* v = k.values + static_cast<ptrdiff_t>(rows[j]) * k.width + cols[j];
        g00[j] = v[0];
        g10[j] = v[1];
        g01[j] = v[k.width];
        g11[j] = v[k.width + 1];
      }
      __builtin_memcpy(&v00, g00, sizeof(V4));
      __builtin_memcpy(&v10, g10, sizeof(V4));
      __builtin_memcpy(&v01, g01, sizeof(V4));
      __builtin_memcpy(&v11, g11, sizeof(V4));
    }
    const V4 bottom = v00 + tx * (v10 - v00);
    const V4 top = v01 + tx * (v11 - v01);
    const V4 interpolated = bottom + ty * (top - bottom);
    const V4 ox = gx - cx;
    const V4 oy = gy - cy;
    const V4 out2 = ox * ox + oy * oy;
    V4 outside;
    for (int j = 0; j < 4; ++j) outside[j] = std::sqrt(out2[j]);  // sqrtps with -fno-math-errno
    V4 d = interpolated + vres * outside;
    d = d < vcap ? d : vcap;
    if (start + 4 > points.count) {  // drop the padding lanes of the last block
      for (size_t j = points.count - start; j < 4; ++j) d[j] = 0.0f;
    }
    acc += d;
  }
  // Lane sums in a fixed order: deterministic, if not the scalar summation order.
  const double total =
      (static_cast<double>(acc[0]) + acc[1]) + (static_cast<double>(acc[2]) + acc[3]);
  return total;
}

}  // namespace psoloc
