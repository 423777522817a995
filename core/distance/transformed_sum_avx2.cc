// The AVX2 fitness kernel: the portable kernel's operations on eight lanes. Compiled
// with target("avx2") (not "fma": a fused multiply-add would round differently from
// the portable kernel), called only when the CPU has AVX2. (Tried and dropped: a
// 4-lane last block for 1 to 4 leftover points, e.g. the 33rd beam: no faster,
// the accumulator spilled to the stack.)

#if defined(__x86_64__)

#include <immintrin.h>

#include <cstring>

#include "core/distance/transformed_sum_kernels.h"

namespace psoloc {
namespace {

using V8 = float __attribute__((vector_size(32)));
using I8 = int __attribute__((vector_size(32)));

// No lambdas or helpers here: they would not inherit the target attribute (the
// plain inline fold_pose() is inlined as AVX2 code).
template <bool kPaired>
__attribute__((target("avx2"))) double sum_avx2(const SumField& field, double pose_x, double pose_y,
                                                double pose_theta, const float* xs, const float* ys,
                                                size_t count, float cap) {
  const TransformedSumArgs a = fold_pose(field, pose_x, pose_y, pose_theta, xs, ys, count, cap);
  const V8 vc = _mm256_set1_ps(a.c), vs = _mm256_set1_ps(a.s);
  const V8 vax = _mm256_set1_ps(a.ax), vay = _mm256_set1_ps(a.ay);
  const V8 zero = _mm256_setzero_ps();
  const V8 vhx = _mm256_set1_ps(a.hi_fx), vhy = _mm256_set1_ps(a.hi_fy);
  const V8 vres = _mm256_set1_ps(a.res), vcap = _mm256_set1_ps(a.cap);
  const V8 vrow = _mm256_set1_ps(static_cast<float>(a.width));
  const float* values = a.values;
  const int width = a.width;
  // The real lanes of the last block.
  const int tail = static_cast<int>(a.count % 8);
  const I8 tail_lanes =
      I8{0, 1, 2, 3, 4, 5, 6, 7} < I8{tail, tail, tail, tail, tail, tail, tail, tail};
  V8 acc = zero;
  for (size_t start = 0; start < a.count; start += 8) {
    const V8 px = _mm256_loadu_ps(a.xs + start);
    const V8 py = _mm256_loadu_ps(a.ys + start);
    // From here on, the portable kernel's operations, lane for lane.
    const V8 gx = vax + vc * px - vs * py;
    const V8 gy = vay + vs * px + vc * py;
    // maxps(g, 0) is exactly g > 0 ? g : 0 (NaN -> 0), minps(c, h) is c < h ? c : h;
    // GCC emits a compare and a mask for the first.
    const V8 cx = _mm256_min_ps(_mm256_max_ps(gx, zero), vhx);
    const V8 cy = _mm256_min_ps(_mm256_max_ps(gy, zero), vhy);
    // Truncation in one instruction instead of two conversions: the same value
    // for 0 <= c < 2^31, and c < width here.
    const V8 fix = _mm256_round_ps(cx, _MM_FROUND_TO_ZERO | _MM_FROUND_NO_EXC);
    const V8 fiy = _mm256_round_ps(cy, _MM_FROUND_TO_ZERO | _MM_FROUND_NO_EXC);
    const V8 tx = cx - fix;
    const V8 ty = cy - fiy;
    V8 v00, v10, v01, v11;
    if constexpr (kPaired) {
      const I8 node = __builtin_convertvector(fiy * vrow + fix, I8);
      // Two 8-byte loads per point, as in the portable kernel, paired as points
      // 0, 1 | 4, 5 and 2, 3 | 6, 7: the in-lane shuffles then give each corner in
      // point order. (Four 4 x 64-bit gathers instead: 110 ns per fitness
      // evaluation, these loads 87 ns; BM_FitnessPerBeam.)
      double b[8], t[8];
      for (int j = 0; j < 8; ++j) {
        std::memcpy(&b[j], values + node[j], sizeof(double));
        std::memcpy(&t[j], values + node[j] + width, sizeof(double));
      }
      const V8 b0 = V8(_mm256_setr_pd(b[0], b[1], b[4], b[5]));
      const V8 b1 = V8(_mm256_setr_pd(b[2], b[3], b[6], b[7]));
      const V8 t0 = V8(_mm256_setr_pd(t[0], t[1], t[4], t[5]));
      const V8 t1 = V8(_mm256_setr_pd(t[2], t[3], t[6], t[7]));
      v00 = _mm256_shuffle_ps(b0, b1, 0x88);  // even floats: corner (i, j)
      v10 = _mm256_shuffle_ps(b0, b1, 0xdd);  // odd floats: corner (i + 1, j)
      v01 = _mm256_shuffle_ps(t0, t1, 0x88);
      v11 = _mm256_shuffle_ps(t0, t1, 0xdd);
    } else {
      const I8 ix = __builtin_convertvector(fix, I8);
      const I8 iy = __builtin_convertvector(fiy, I8);
      alignas(32) int cols[8], rows[8];
      alignas(32) float g00[8], g10[8], g01[8], g11[8];
      std::memcpy(cols, &ix, sizeof(cols));
      std::memcpy(rows, &iy, sizeof(rows));
      for (int j = 0; j < 8; ++j) {
        const float* v = values + static_cast<ptrdiff_t>(rows[j]) * width + cols[j];
        g00[j] = v[0];
        g10[j] = v[1];
        g01[j] = v[width];
        g11[j] = v[width + 1];
      }
      v00 = _mm256_load_ps(g00);
      v10 = _mm256_load_ps(g10);
      v01 = _mm256_load_ps(g01);
      v11 = _mm256_load_ps(g11);
    }
    const V8 bottom_row = v00 + tx * (v10 - v00);
    const V8 top_row = v01 + tx * (v11 - v01);
    const V8 interpolated = bottom_row + ty * (top_row - bottom_row);
    const V8 ox = gx - cx;
    const V8 oy = gy - cy;
    const V8 out2 = ox * ox + oy * oy;
    V8 d = interpolated + vres * V8(_mm256_sqrt_ps(out2));  // IEEE sqrt, as sqrtps
    d = d < vcap ? d : vcap;
    if (start + 8 > a.count) d = tail_lanes ? d : zero;  // drop the padding lanes
    acc += d;
  }
  // sum_lanes() in vector form, the same additions in the same order:
  // ((l0 + l1) + (l2 + l3)) + ((l4 + l5) + (l6 + l7)) in double.
  const __m256d lo = _mm256_cvtps_pd(_mm256_castps256_ps128(acc));    // l0 .. l3
  const __m256d hi = _mm256_cvtps_pd(_mm256_extractf128_ps(acc, 1));  // l4 .. l7
  const __m256d pairs = _mm256_hadd_pd(lo, hi);                       // l0+l1, l4+l5 | l2+l3, l6+l7
  const __m128d halves = _mm_add_pd(_mm256_castpd256_pd128(pairs), _mm256_extractf128_pd(pairs, 1));
  return _mm_cvtsd_f64(_mm_add_sd(halves, _mm_unpackhi_pd(halves, halves)));
}

}  // namespace

double transformed_sum_avx2(const SumField& field, double pose_x, double pose_y, double pose_theta,
                            const float* xs, const float* ys, size_t count, float cap) {
  return field.paired ? sum_avx2<true>(field, pose_x, pose_y, pose_theta, xs, ys, count, cap)
                      : sum_avx2<false>(field, pose_x, pose_y, pose_theta, xs, ys, count, cap);
}

}  // namespace psoloc

#endif  // defined(__x86_64__)
