#pragma once

// DistanceField: the default nearest-wall distance. A precomputed exact Euclidean
// distance field (float, one value per node) with bilinear lookup. Wall maps get
// the exact point-to-segment distance at every node (through SegmentIndex); grids
// get an exact EDT over the occupied cell centres (euclidean_distance_transform.h),
// on a lattice in the grid's own frame, so a rotated origin stays exact.
//
// Error of the lookup: the distance is 1-Lipschitz and bilinear weights are a convex
// combination, so |lookup - exact| <= resolution / sqrt(2) (plus float rounding);
// tests/core/distance/test_distance_field.cc measures it. Outside the field a point
// is clamped to the field's box and the distance to the box is added.
//
// This is the fitness hot path: distances() is one inlined loop, no virtual call
// per point (see tests/bench/bench_distance.cc). transformed_sum() reads each
// cell's two corner pairs as two 8-byte loads instead of four scalar gathers, at no
// memory cost. (A cell-packed copy, one 16-byte load per point, needed 5x the
// memory: 1.25 MB for the bundled workspace, past a 512 KB L2, and was no faster.)
// It runs one of two kernels (fitness_kernel.h, transformed_sum_kernels.h): 4 lanes
// portable, or 8 lanes with AVX2 where the CPU has it (chosen at run time; the build
// is baseline x86-64), with bit-identical sums. AVX2 cut a PSO run from 0.89 to
// 0.69 ms, 8.3 M instead of 10.7 M instructions (docs/results/microbench.md,
// "Runtime AVX2 path").

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <span>
#include <vector>

#include "core/common/result.h"
#include "core/distance/fitness_kernel.h"
#include "core/distance/nearest_wall_distance.h"
#include "core/distance/transformed_sum_kernels.h"
#include "core/map/map.h"

namespace psoloc {

class DistanceField final : public NearestWallDistance {
 public:
  static constexpr size_t kDefaultMaxNodes = 50'000'000;  // 200 MB of floats
  // The paired loads compute the node index in float, exact below 2^24; larger
  // fields use four scalar gathers per point.
  static constexpr size_t kMaxPairedNodes = size_t{1} << 24;

  // Covers the map's bounds plus config.field_margin_m at config.field_resolution_m.
  // Fails on an invalid map, a map without walls, bad parameters, or a field of
  // more than max_nodes nodes. transformed_sum() uses paired loads when the field
  // has at most max_paired_nodes nodes (capped at kMaxPairedNodes; 0: never, for tests).
  static Result<DistanceField> build(const Map& map, const DistanceConfig& config,
                                     size_t max_nodes = kDefaultMaxNodes,
                                     size_t max_paired_nodes = kMaxPairedNodes);

  double distance(const Eigen::Vector2d& p) const override {
    return lookup(static_cast<float>(p.x()), static_cast<float>(p.y()));
  }
  void distances(std::span<const Eigen::Vector2f> points, std::span<float> out) const override;

  // Bilinear lookup at a map-frame point.
  float lookup(float x, float y) const {
    if (!rotated_) return lookup_local(x, y);
    const float dx = x - frame_x_;
    const float dy = y - frame_y_;
    return lookup_local(cos_ * dx + sin_ * dy, cos_ * dy - sin_ * dx);
  }

  // Robot-frame points as structure of arrays, zero-padded to whole blocks of the
  // widest kernel (8 lanes), for transformed_sum.
  static constexpr size_t kBlock = 8;
  struct BlockedPoints {
    std::vector<float> xs, ys;  // size: count rounded up to a multiple of kBlock
    size_t count = 0;
  };
  static BlockedPoints block_points(std::span<const Eigen::Vector2f> points);

  // The fitness hot loop, fused: the sum over the points of
  // min(distance(pose * p), cap), four or eight points at a time: the transform,
  // clamping and interpolation are vector operations around the corner loads, ~3x
  // fewer instructions per point than lookup() in a loop with 4 lanes (callgrind).
  // Under a NaN pose every point counts as the cap. Same bits with either kernel.
  double transformed_sum(double pose_x, double pose_y, double pose_theta,
                         const BlockedPoints& points, float cap) const;

  // The kernel transformed_sum() runs: best_fitness_kernel() after build(). Tests and
  // benchmarks force one to compare; fails, changing nothing, for a kernel this CPU
  // or build cannot run.
  Status set_fitness_kernel(FitnessKernel kernel);
  FitnessKernel fitness_kernel() const { return fitness_kernel_; }

  int width() const { return width_; }    // nodes along the field's x
  int height() const { return height_; }  // nodes along the field's y
  double resolution_m() const { return resolution_; }
  bool paired_loads() const { return paired_; }
  size_t memory_bytes() const { return values_.size() * sizeof(float); }  // heap
  // Node (i, j) in the field frame: the map frame, except for a grid with a rotated
  // origin, where it is the grid's origin frame.
  Eigen::Vector2d node_position(int i, int j) const {
    return {x0_ + static_cast<double>(i) * resolution_, y0_ + static_cast<double>(j) * resolution_};
  }
  float node_value(int i, int j) const {
    return values_[static_cast<size_t>(j) * static_cast<size_t>(width_) + static_cast<size_t>(i)];
  }

 private:
  DistanceField() = default;
  void rebuild_kernel();

 public:
  DistanceField(const DistanceField& other) { *this = other; }
  DistanceField(DistanceField&& other) noexcept { *this = std::move(other); }
  DistanceField& operator=(const DistanceField& other);
  DistanceField& operator=(DistanceField&& other) noexcept;

 private:
  // The lookup's state by value: distances() copies it into locals so the
  // compiler keeps it in registers (through `this` it reloads every field after
  // each float store to `out`, which might alias them).
  struct Kernel {
    const float* values = nullptr;
    int width = 0;
    int height = 0;
    float x0 = 0.0f, y0 = 0.0f, inv_res = 0.0f, res = 0.0f;
    float max_fx = 0.0f, max_fy = 0.0f;  // width - 1, height - 1
    // Just below max_fx, max_fy: clamping there keeps the cell index <= size - 2
    // without an integer min (SSE2 has none); the lost interpolation weight is
    // < 1e-3 of a cell.
    float hi_fx = 0.0f, hi_fy = 0.0f;

    float operator()(float lx, float ly) const {
      const float fx = (lx - x0) * inv_res;
      const float fy = (ly - y0) * inv_res;
      // Clamp into the field (NaN goes to 0 and stays NaN through the outside term).
      float cx = fx > 0.0f ? fx : 0.0f;
      float cy = fy > 0.0f ? fy : 0.0f;
      cx = cx < max_fx ? cx : max_fx;
      cy = cy < max_fy ? cy : max_fy;
      int ix = static_cast<int>(cx);
      int iy = static_cast<int>(cy);
      ix = ix < width - 2 ? ix : width - 2;
      iy = iy < height - 2 ? iy : height - 2;
      const float tx = cx - static_cast<float>(ix);
      const float ty = cy - static_cast<float>(iy);
      const float* v = values + static_cast<ptrdiff_t>(iy) * width + ix;
      const float bottom = v[0] + tx * (v[1] - v[0]);
      const float top = v[width] + tx * (v[width + 1] - v[width]);
      float d = bottom + ty * (top - bottom);
      if (fx != cx || fy != cy) {
        const float ox = fx - cx;
        const float oy = fy - cy;
        d += res * std::sqrt(ox * ox + oy * oy);
      }
      return d;
    }
  };

  float lookup_local(float lx, float ly) const { return kernel_(lx, ly); }

  std::vector<float> values_;  // row-major, height_ rows of width_
  int width_ = 0;
  int height_ = 0;
  double x0_ = 0.0, y0_ = 0.0, resolution_ = 0.0;  // node (0, 0) in the field frame, m
  Kernel kernel_;         // points into values_: rebuilt by every copy and move
  SumField sum_field_;    // transformed_sum()'s constants, rebuilt with kernel_
  bool rotated_ = false;  // field frame != map frame
  bool paired_ = false;   // transformed_sum() with paired loads
  FitnessKernel fitness_kernel_ = FitnessKernel::kPortable;
  float frame_x_ = 0.0f, frame_y_ = 0.0f, cos_ = 1.0f, sin_ = 0.0f;
};

}  // namespace psoloc
