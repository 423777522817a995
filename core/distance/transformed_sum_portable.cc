// The portable fitness kernel: four lanes with GCC/Clang vector extensions (SSE2 on
// x86-64, NEON on ARM); only the corner loads per point are scalar. Two 4-lane
// accumulators, even and odd 4-blocks, mirror the AVX2 kernel's 8 lanes.

#include <cmath>
#include <cstring>

#include "core/distance/transformed_sum_kernels.h"

namespace psoloc {
namespace {

using V4 = float __attribute__((vector_size(16)));
using I4 = int __attribute__((vector_size(16)));
using D2 = double __attribute__((vector_size(16)));

V4 splat(float x) { return V4{x, x, x, x}; }

template <bool kPaired>
double sum_portable(const SumField& field, double pose_x, double pose_y, double pose_theta,
                    const float* xs, const float* ys, size_t count, float cap) {
  const TransformedSumArgs a = fold_pose(field, pose_x, pose_y, pose_theta, xs, ys, count, cap);
  const V4 vc = splat(a.c), vs = splat(a.s), vax = splat(a.ax), vay = splat(a.ay);
  const V4 zero = splat(0.0f), vhx = splat(a.hi_fx), vhy = splat(a.hi_fy);
  const V4 vres = splat(a.res), vcap = splat(a.cap), vrow = splat(static_cast<float>(a.width));
  const float* values = a.values;
  const int width = a.width;

  // The capped distances of points start .. start + 3 (padding lanes dropped).
  const auto block = [&](size_t start) {
    V4 px, py;
    std::memcpy(&px, a.xs + start, sizeof(V4));
    std::memcpy(&py, a.ys + start, sizeof(V4));
    const V4 gx = vax + vc * px - vs * py;
    const V4 gy = vay + vs * px + vc * py;
    // Clamp into the field (NaN goes to 0 and stays NaN through the outside term).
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
      const float* p0 = values + node[0];
      const float* p1 = values + node[1];
      const float* p2 = values + node[2];
      const float* p3 = values + node[3];
      std::memcpy(&b0, p0, sizeof(double));
      std::memcpy(&b1, p1, sizeof(double));
      std::memcpy(&b2, p2, sizeof(double));
      std::memcpy(&b3, p3, sizeof(double));
      std::memcpy(&t0, p0 + width, sizeof(double));
      std::memcpy(&t1, p1 + width, sizeof(double));
      std::memcpy(&t2, p2 + width, sizeof(double));
      std::memcpy(&t3, p3 + width, sizeof(double));
      const D2 b01 = {b0, b1}, b23 = {b2, b3}, t01 = {t0, t1}, t23 = {t2, t3};
      V4 rb01, rb23, rt01, rt23;  // the same bits as four floats
      std::memcpy(&rb01, &b01, sizeof(V4));
      std::memcpy(&rb23, &b23, sizeof(V4));
      std::memcpy(&rt01, &t01, sizeof(V4));
      std::memcpy(&rt23, &t23, sizeof(V4));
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
      std::memcpy(cols, &ix, sizeof(cols));
      std::memcpy(rows, &iy, sizeof(rows));
      for (int j = 0; j < 4; ++j) {
        const float* v = values + static_cast<ptrdiff_t>(rows[j]) * width + cols[j];
        g00[j] = v[0];
        g10[j] = v[1];
        g01[j] = v[width];
        g11[j] = v[width + 1];
      }
      std::memcpy(&v00, g00, sizeof(V4));
      std::memcpy(&v10, g10, sizeof(V4));
      std::memcpy(&v01, g01, sizeof(V4));
      std::memcpy(&v11, g11, sizeof(V4));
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
    if (start + 4 > a.count) {  // drop the padding lanes of the last block
      const int real = static_cast<int>(a.count - start);
      d = I4{0, 1, 2, 3} < I4{real, real, real, real} ? d : zero;
    }
    return d;
  };

  V4 even = zero, odd = zero;  // lanes 0-3 and 4-7 of the 8-lane accumulator
  for (size_t start = 0; start < a.count; start += 8) {
    even += block(start);
    // A block of padding only adds +0 to lanes that are never -0 (they start at +0,
    // and a sum is -0 only if both terms are): skipping it changes no bit.
    if (start + 4 < a.count) odd += block(start + 4);
  }
  float lanes[kSumLanes];
  std::memcpy(lanes, &even, sizeof(V4));
  std::memcpy(lanes + 4, &odd, sizeof(V4));
  return sum_lanes(lanes);
}

}  // namespace

double transformed_sum_portable(const SumField& field, double pose_x, double pose_y,
                                double pose_theta, const float* xs, const float* ys, size_t count,
                                float cap) {
  return field.paired ? sum_portable<true>(field, pose_x, pose_y, pose_theta, xs, ys, count, cap)
                      : sum_portable<false>(field, pose_x, pose_y, pose_theta, xs, ys, count, cap);
}

}  // namespace psoloc
