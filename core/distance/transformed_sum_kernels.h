#pragma once

// The kernels behind DistanceField::transformed_sum (internal to core/distance):
// the sum over the points of min(distance(g), cap), g = a + R p / res the point in
// grid units. One portable kernel (4 lanes) and, on x86-64, one AVX2 kernel (8 lanes).
//
// Bit-identical by construction: lane j of the 8-lane accumulator sums the points
// 8 k + j; the portable kernel keeps two 4-lane accumulators for the even and odd
// 4-blocks, so it holds the same eight partial sums, built by the same float
// operations in the same order. sum_lanes() reduces them in one fixed order.

#include <cmath>
#include <cstddef>

#include "core/distance/fast_sincos.h"

namespace psoloc {

// A field's constants for the kernels; DistanceField keeps one, rebuilt with it.
struct SumField {
  const float* values = nullptr;     // field nodes, row-major
  int width = 0;                     // nodes per row
  bool paired = false;               // two 8-byte corner loads per point (< 2^24 nodes)
  float x0 = 0.0f, y0 = 0.0f;        // node (0, 0) in the field frame, m
  float inv_res = 0.0f, res = 0.0f;  // grid units per m, m per grid unit
  float hi_fx = 0.0f, hi_fy = 0.0f;  // clamp bounds, just below width - 1, height - 1
  bool rotated = false;              // field frame != map frame (a grid's rotated origin)
  float frame_x = 0.0f, frame_y = 0.0f, cos = 1.0f, sin = 0.0f;  // the field frame
  double yaw = 0.0;  // atan2(sin, cos), once per field rather than per evaluation
};

// Everything a kernel's loop reads, folded once per pose.
struct TransformedSumArgs {
  const float* values = nullptr;
  int width = 0;
  float c = 1.0f, s = 0.0f;    // cos, sin of the heading, divided by the resolution
  float ax = 0.0f, ay = 0.0f;  // the pose's position in grid units
  float hi_fx = 0.0f, hi_fy = 0.0f;
  float res = 0.0f;
  float cap = 0.0f;           // per-point truncation, m
  const float* xs = nullptr;  // robot-frame points, padded to a multiple of kSumLanes
  const float* ys = nullptr;
  size_t count = 0;  // real points; the padding lanes are computed, then dropped
};

// The pose in the field frame, folded with the grid scale: g = a + R p / res. Inlined
// into each kernel (into the AVX2 one too: same double operations, no FMA), so the
// loop's inputs stay in registers.
inline TransformedSumArgs fold_pose(const SumField& f, double pose_x, double pose_y,
                                    double pose_theta, const float* xs, const float* ys,
                                    size_t count, float cap) {
  double fx0 = pose_x, fy0 = pose_y, ftheta = pose_theta;
  if (f.rotated) {
    const double dx = pose_x - f.frame_x, dy = pose_y - f.frame_y;
    fx0 = f.cos * dx + f.sin * dy;
    fy0 = f.cos * dy - f.sin * dx;
    ftheta = pose_theta - f.yaw;
  }
  const SinCos sc = fast_sincos(ftheta);
  TransformedSumArgs a;
  a.values = f.values;
  a.width = f.width;
  a.c = static_cast<float>(sc.cos) * f.inv_res;
  a.s = static_cast<float>(sc.sin) * f.inv_res;
  a.ax = (static_cast<float>(fx0) - f.x0) * f.inv_res;
  a.ay = (static_cast<float>(fy0) - f.y0) * f.inv_res;
  a.hi_fx = f.hi_fx;
  a.hi_fy = f.hi_fy;
  a.res = f.res;
  a.cap = cap;
  a.xs = xs;
  a.ys = ys;
  a.count = count;
  return a;
}

inline constexpr size_t kSumLanes = 8;

// The eight partial sums in one fixed order, in double.
inline double sum_lanes(const float (&lanes)[kSumLanes]) {
  return ((static_cast<double>(lanes[0]) + lanes[1]) + (static_cast<double>(lanes[2]) + lanes[3])) +
         ((static_cast<double>(lanes[4]) + lanes[5]) + (static_cast<double>(lanes[6]) + lanes[7]));
}

// The sum for a map-frame pose over `count` points (xs, ys padded to kSumLanes).
double transformed_sum_portable(const SumField& field, double pose_x, double pose_y,
                                double pose_theta, const float* xs, const float* ys, size_t count,
                                float cap);
#if defined(__x86_64__)
// The same; needs AVX2 (fitness_kernel_supported(FitnessKernel::kAvx2)).
double transformed_sum_avx2(const SumField& field, double pose_x, double pose_y, double pose_theta,
                            const float* xs, const float* ys, size_t count, float cap);
#endif

}  // namespace psoloc
