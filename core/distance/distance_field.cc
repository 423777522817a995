#include "core/distance/distance_field.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <string>

#include "core/distance/euclidean_distance_transform.h"
#include "core/distance/segment_index.h"
#include "core/distance/transformed_sum_kernels.h"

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
  field.fitness_kernel_ = best_fitness_kernel();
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
  sum_field_.values = kernel_.values;
  sum_field_.width = width_;
  sum_field_.paired = paired_;
  sum_field_.x0 = kernel_.x0;
  sum_field_.y0 = kernel_.y0;
  sum_field_.inv_res = kernel_.inv_res;
  sum_field_.res = kernel_.res;
  sum_field_.hi_fx = kernel_.hi_fx;
  sum_field_.hi_fy = kernel_.hi_fy;
  sum_field_.rotated = rotated_;
  sum_field_.frame_x = frame_x_;
  sum_field_.frame_y = frame_y_;
  sum_field_.cos = cos_;
  sum_field_.sin = sin_;
  sum_field_.yaw = std::atan2(static_cast<double>(sin_), static_cast<double>(cos_));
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
  fitness_kernel_ = other.fitness_kernel_;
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
  fitness_kernel_ = other.fitness_kernel_;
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

Status DistanceField::set_fitness_kernel(FitnessKernel kernel) {
  if (!fitness_kernel_supported(kernel)) {
    return make_error("fitness_kernel: " + to_string(kernel) +
                      " is not supported by this CPU or build");
  }
  fitness_kernel_ = kernel;
  return Status::Ok();
}

double DistanceField::transformed_sum(double pose_x, double pose_y, double pose_theta,
                                      const BlockedPoints& points, float cap) const {
  assert(points.xs.size() >= (points.count + kBlock - 1) / kBlock * kBlock &&
         points.ys.size() == points.xs.size());
  static_assert(kBlock == kSumLanes);
#if defined(__x86_64__)
  if (fitness_kernel_ == FitnessKernel::kAvx2) {
    return transformed_sum_avx2(sum_field_, pose_x, pose_y, pose_theta, points.xs.data(),
                                points.ys.data(), points.count, cap);
  }
#endif
  return transformed_sum_portable(sum_field_, pose_x, pose_y, pose_theta, points.xs.data(),
                                  points.ys.data(), points.count, cap);
}

}  // namespace psoloc
