#pragma once

// Standard test functions and a recording objective for the optimizer tests.

#include <Eigen/Core>
#include <cmath>
#include <memory>
#include <numbers>
#include <span>
#include <vector>

#include "core/optimize/optimizer.h"

namespace psoloc::testing {

// Remembers every batch the optimizer asked for, to check bounds and counts.
struct EvaluationLog {
  std::vector<Eigen::MatrixXd> batches;
  int64_t total_columns() const {
    int64_t total = 0;
    for (const auto& batch : batches) total += batch.cols();
    return total;
  }
};

using PointFunction = double (*)(const Eigen::Ref<const Eigen::VectorXd>& x);

inline BatchObjective batch_of(PointFunction f, std::shared_ptr<EvaluationLog> log = nullptr) {
  return [f, log](const Eigen::Ref<const Eigen::MatrixXd>& positions, std::span<double> fitness) {
    if (log) log->batches.emplace_back(positions);
    for (Eigen::Index i = 0; i < positions.cols(); ++i)
      fitness[static_cast<size_t>(i)] = f(positions.col(i));
  };
}

inline SearchBox cube(int dims, double lo, double hi) {
  return SearchBox{Eigen::VectorXd::Constant(dims, lo), Eigen::VectorXd::Constant(dims, hi),
                   std::vector<bool>(static_cast<size_t>(dims), false)};
}

// Sphere with its minimum 0 at (1, -2, 0.5) (repeating for more dimensions).
inline double shifted_sphere(const Eigen::Ref<const Eigen::VectorXd>& x) {
  constexpr double kCentre[] = {1.0, -2.0, 0.5};
  double sum = 0.0;
  for (Eigen::Index d = 0; d < x.size(); ++d)
    sum += (x[d] - kCentre[d % 3]) * (x[d] - kCentre[d % 3]);
  return sum;
}

// Rastrigin, minimum 0 at the origin, local minima ~1 apart on the integer grid.
inline double rastrigin(const Eigen::Ref<const Eigen::VectorXd>& x) {
  double sum = 10.0 * static_cast<double>(x.size());
  for (Eigen::Index d = 0; d < x.size(); ++d)
    sum += x[d] * x[d] - 10.0 * std::cos(2.0 * std::numbers::pi * x[d]);
  return sum;
}

// Ackley, minimum 0 at the origin.
inline double ackley(const Eigen::Ref<const Eigen::VectorXd>& x) {
  const double n = static_cast<double>(x.size());
  double squares = 0.0;
  double cosines = 0.0;
  for (Eigen::Index d = 0; d < x.size(); ++d) {
    squares += x[d] * x[d];
    cosines += std::cos(2.0 * std::numbers::pi * x[d]);
  }
  return -20.0 * std::exp(-0.2 * std::sqrt(squares / n)) - std::exp(cosines / n) + 20.0 +
         std::numbers::e;
}

// A pose-like problem (x m, y m, heading rad) whose heading minimum lies just
// above -pi: from the upper side the short way there crosses the +-pi boundary.
constexpr double kHeadingTarget = -std::numbers::pi + 0.2;
inline double heading_bowl(const Eigen::Ref<const Eigen::VectorXd>& x) {
  return (x[0] - 1.0) * (x[0] - 1.0) + (x[1] - 2.0) * (x[1] - 2.0) +
         (1.0 - std::cos(x[2] - kHeadingTarget));
}
inline SearchBox pose_box() {
  return SearchBox{Eigen::Vector3d(0.0, 0.0, -std::numbers::pi),
                   Eigen::Vector3d(4.0, 3.2, std::numbers::pi),
                   {false, false, true}};
}
// Seeds every individual on the far side of +pi from the heading minimum.
inline void seed_upper_headings(Rng& rng, Eigen::Ref<Eigen::VectorXd> position) {
  position[0] = rng.uniform(0.0, 4.0);
  position[1] = rng.uniform(0.0, 3.2);
  position[2] = rng.uniform(2.0, 3.0);
}

inline double wrapped_distance(double a, double b) {
  return std::abs(std::remainder(a - b, 2.0 * std::numbers::pi));
}

inline bool inside(const SearchBox& box, const Eigen::MatrixXd& positions) {
  for (Eigen::Index i = 0; i < positions.cols(); ++i) {
    for (int d = 0; d < box.dimensions(); ++d) {
      const double v = positions(d, i);
      const bool ok = box.periodic[static_cast<size_t>(d)]
                          ? (v >= box.lower[d] && v < box.upper[d])
                          : (v >= box.lower[d] && v <= box.upper[d]);
      if (!ok) return false;
    }
  }
  return true;
}

}  // namespace psoloc::testing
