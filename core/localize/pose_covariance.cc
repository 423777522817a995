#include "core/localize/pose_covariance.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/geometry/angle.h"

namespace psoloc {
namespace {

// Stencil of the d^2 / 2 Hessian (the wall normal's outer product). Wider than the
// distance field's cells (2 cm by default) so the bilinear lookup's rounding at the
// wall barely shows (an error of about (cell / 2)^2 / h^2, 4 % here), narrower than
// the features a scan resolves, so near a corner it still sees one wall or both.
constexpr double kNormalStencilM = 0.05;

// A variance this large stands in for "unknown" when no prior bounds a direction
// that the information does not see: (1 km)^2.
constexpr double kUnboundedVariance = 1e6;

// A position direction is seen by a scan when at least this many points see it
// (seen_information()).
constexpr double kMinPointsPerDirection = 2.0;

// Tukey's line (fit_residual_scale()) needs its outer thirds this far apart in
// depth to tell a slope from the scatter; else every point gets one scale.
constexpr double kMinDepthRunM = 0.1;

// Eigenvalues of U below this share of its largest are the unseen directions that
// seen_projection() removed (zero up to rounding).
constexpr double kPseudoInverseTolerance = 1e-9;

// How far checked_against_the_fitness() probes the scan's cost, in sigmas of the
// Laplace covariance: far enough that the growth is above the cost's rounding,
// within the residual scale for any direction more than four points see.
constexpr double kProbeSigmas = 2.0;
// A variance this large along an axis is the search space's prior, not the scan's:
// (1 m)^2, more than any match's.
constexpr double kUnseenVariance = 1.0;
// A probe that moves no point farther than this measures the distance field's
// bilinear interpolation (2 cm cells by default) and the search's precision, not
// the scan: an axis that well seen is left to the approximation.
constexpr double kMinProbeDisplacementM = 0.01;

// The outer product n n^T of the nearest wall's normal at q: the Hessian of d^2 / 2
// (exactly n n^T beside a straight wall, on either side of it), clamped to [0, I].
Eigen::Matrix2d normal_outer_product(const NearestWallDistance& distance,
                                     const Eigen::Vector2d& q) {
  const double h = kNormalStencilM;
  auto f = [&](double dx, double dy) {
    const double d = distance.distance(q + Eigen::Vector2d(dx, dy));
    return 0.5 * d * d;
  };
  const double f0 = f(0.0, 0.0);
  Eigen::Matrix2d hessian;
  hessian(0, 0) = (f(h, 0.0) - 2.0 * f0 + f(-h, 0.0)) / (h * h);
  hessian(1, 1) = (f(0.0, h) - 2.0 * f0 + f(0.0, -h)) / (h * h);
  hessian(0, 1) = (f(h, h) - f(h, -h) - f(-h, h) + f(-h, -h)) / (4.0 * h * h);
  hessian(1, 0) = hessian(0, 1);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(hessian);
  const Eigen::Vector2d values = eigen.eigenvalues().cwiseMax(0.0).cwiseMin(1.0);
  return eigen.eigenvectors() * values.asDiagonal() * eigen.eigenvectors().transpose();
}

// The projection onto the directions at least kMinPointsPerDirection points see.
Eigen::Matrix3d seen_projection(const Eigen::Matrix3d& unit_information) {
  // Each point's n n^T has eigenvalues in [0, 1], so an eigenvalue of the position
  // block counts the points that see that direction. A direction one point sees is
  // fit exactly by the search whatever the truth: that point's small residual is
  // the search's choice, not evidence; two that fit at once are. One beam end 2 mm
  // from a door jamb gave a 7.5 cm sigma along a corridor to a match 20 cm off it,
  // on three scans in a row, where the truth's sigma was the whole map (office,
  // Pepper +-5 %, run seed 4000027: fixed 22 cm off).
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> position(
      unit_information.topLeftCorner<2, 2>());
  Eigen::Matrix3d keep = Eigen::Matrix3d::Identity();
  for (int k = 0; k < 2; ++k) {
    if (position.eigenvalues()(k) >= kMinPointsPerDirection) continue;
    Eigen::Vector3d u = Eigen::Vector3d::Zero();
    u.head<2>() = position.eigenvectors().col(k);
    keep -= u * u.transpose();
  }
  return keep;
}

}  // namespace

Eigen::Matrix3d seen_information(const Eigen::Matrix3d& unit_information) {
  const Eigen::Matrix3d keep = seen_projection(unit_information);
  return keep * unit_information * keep;
}

Eigen::Matrix3d seen_sandwich_information(const ScanInformation& info) {
  // Eq. (3) weighs every point alike, so its fit's covariance is the M-estimator's
  // sandwich C^-1 U C^-1 (U = sum J^T N J, the sign's variance per point; C = sum
  // J^T N J / a_i, the expected cost's curvature), whose inverse is C U^+ C on
  // the seen directions. With one scale for all points it is U / a^2.
  const Eigen::Matrix3d keep = seen_projection(info.unit_information);
  const Eigen::Matrix3d u = keep * info.unit_information * keep;
  const Eigen::Matrix3d curvature = keep * info.curvature * keep;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(0.5 * (u + u.transpose()));
  const double largest = std::max(eigen.eigenvalues().maxCoeff(), 0.0);
  const Eigen::Vector3d inverse = eigen.eigenvalues().unaryExpr(
      [&](double value) { return value > kPseudoInverseTolerance * largest ? 1.0 / value : 0.0; });
  const Eigen::Matrix3d u_plus =
      eigen.eigenvectors() * inverse.asDiagonal() * eigen.eigenvectors().transpose();
  const Eigen::Matrix3d information = curvature * u_plus * curvature;
  return 0.5 * (information + information.transpose());
}

ScanInformation scan_information(const NearestWallDistance& distance,
                                 std::span<const Eigen::Vector2f> robot_points, const Pose2& pose,
                                 double truncate_m) {
  ScanInformation out;
  const double c = std::cos(pose.theta);
  const double s = std::sin(pose.theta);
  struct PointTerm {
    Eigen::Matrix3d information;  // J^T N J
    double residual_m = 0.0;      // |r|, the distance to the nearest wall
    double depth_m = 0.0;         // |n . offset|: the wall's distance from the robot along n
  };
  std::vector<PointTerm> terms;
  terms.reserve(robot_points.size());
  for (const Eigen::Vector2f& point : robot_points) {
    const Eigen::Vector2d p = point.cast<double>();
    const Eigen::Vector2d rotated(c * p.x() - s * p.y(), s * p.x() + c * p.y());
    const Eigen::Vector2d q = pose.translation() + rotated;
    const double d = distance.distance(q);
    // A truncated point's cost is flat: it says nothing about the pose.
    if (!std::isfinite(d) || (truncate_m > 0.0 && d >= truncate_m)) continue;
    // d q / d (x, y, theta) = [I | (-rotated.y, rotated.x)].
    Eigen::Matrix<double, 2, 3> jacobian;
    jacobian << 1.0, 0.0, -rotated.y(), 0.0, 1.0, rotated.x();
    const Eigen::Matrix2d normal = normal_outer_product(distance, q);
    terms.push_back({jacobian.transpose() * normal * jacobian, d,
                     std::sqrt(std::max(0.0, rotated.dot(normal * rotated)))});
    out.unit_information += terms.back().information;
  }
  out.points = static_cast<int>(terms.size());
  if (terms.empty()) return out;
  std::vector<double> residuals(terms.size());
  std::vector<double> depths(terms.size());
  for (size_t i = 0; i < terms.size(); ++i) {
    residuals[i] = terms[i].residual_m;
    depths[i] = terms[i].depth_m;
  }
  out.residual_scale = fit_residual_scale(depths, residuals);
  const ResidualScale& scale = out.residual_scale;
  for (const PointTerm& t : terms) {
    out.curvature += t.information / scale.at(t.depth_m);
  }
  return out;
}

ResidualScale fit_residual_scale(std::span<const double> depths_m,
                                 std::span<const double> residuals_m) {
  // Tukey's resistant line through (depth, |r|): the slope from the medians of the
  // outer thirds by depth, the intercept the median of what the slope leaves. Each
  // scale is 1 / g(0), g the density of the unsigned residuals at 0: half of them
  // lie within the median m, so g(0) ~ 0.5 / m and 1 / g(0) = 2 m. For residuals
  // uniform in [-a, a] (the paper's Eq. 5) this is a, the L1 fit's exact asymptotic
  // scale; for Gaussian ones 1.16x the exact sqrt(pi / 2) sigma.
  ResidualScale out;
  const size_t n = std::min(depths_m.size(), residuals_m.size());
  if (n == 0) return out;
  auto median = [](std::vector<double> v) {
    const auto middle = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
    std::nth_element(v.begin(), middle, v.end());
    return *middle;
  };
  std::vector<size_t> order(n);
  for (size_t i = 0; i < n; ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](size_t a, size_t b) { return depths_m[a] < depths_m[b]; });
  const size_t third = n / 3;
  double slope = 0.0;
  if (third > 0) {
    std::vector<double> near_depth, near_residual, far_depth, far_residual;
    for (size_t k = 0; k < third; ++k) {
      near_depth.push_back(depths_m[order[k]]);
      near_residual.push_back(residuals_m[order[k]]);
      far_depth.push_back(depths_m[order[n - 1 - k]]);
      far_residual.push_back(residuals_m[order[n - 1 - k]]);
    }
    const double run = median(far_depth) - median(near_depth);
    if (run > kMinDepthRunM) {
      slope = std::max(0.0, (median(far_residual) - median(near_residual)) / run);
    }
  }
  std::vector<double> left(n);
  for (size_t i = 0; i < n; ++i) left[i] = residuals_m[i] - slope * depths_m[i];
  out.at_robot_m = 2.0 * std::max(0.0, median(left));
  out.per_depth = 2.0 * slope;
  return out;
}

Eigen::Vector3d uniform_prior_variance(const SearchSpace& space) {
  const auto [low, high] = space.bounds();
  const Eigen::Vector2d extent = (high - low).cwiseMax(0.0);
  return {extent.x() * extent.x() / 12.0, extent.y() * extent.y() / 12.0,
          (2.0 * kPi) * (2.0 * kPi) / 12.0};
}

PoseCovariance covariance_from_information(const Eigen::Matrix3d& information,
                                           const Eigen::Vector3d& prior_variance) {
  Eigen::Matrix3d total = 0.5 * (information + information.transpose());
  for (int i = 0; i < 3; ++i) {
    const double v = prior_variance(i);
    if (v > 0.0 && std::isfinite(v)) total(i, i) += 1.0 / v;
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(total);
  const Eigen::Vector3d inverse = eigen.eigenvalues().unaryExpr([](double value) {
    return value > 1.0 / kUnboundedVariance ? 1.0 / value : kUnboundedVariance;
  });
  const PoseCovariance c =
      eigen.eigenvectors() * inverse.asDiagonal() * eigen.eigenvectors().transpose();
  return 0.5 * (c + c.transpose());  // exactly symmetric, not only up to rounding
}

namespace {

// The search space's uniform prior (unbounded without one).
Eigen::Vector3d prior_variance_of(const ScanFitness& fitness) {
  return fitness.space() != nullptr
             ? uniform_prior_variance(*fitness.space())
             : Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
}

// The Laplace covariance from a scan's information, or none when too few points count.
std::optional<PoseCovariance> laplace_covariance(const ScanInformation& info,
                                                 const Eigen::Vector3d& prior) {
  if (info.points < 3) return std::nullopt;
  return covariance_from_information(seen_sandwich_information(info), prior);
}

}  // namespace

std::optional<PoseCovariance> scan_pose_covariance(const ScanFitness& fitness, const Pose2& pose) {
  return laplace_covariance(
      scan_information(fitness.distance(), fitness.points(), pose, fitness.config().truncate_m),
      prior_variance_of(fitness));
}

std::optional<PoseCovariance> match_pose_covariance(const ScanFitness& fitness, const Pose2& pose) {
  return match_pose_covariance(fitness, pose, fitness.points());
}

std::optional<PoseCovariance> match_pose_covariance(const ScanFitness& fitness, const Pose2& pose,
                                                    std::span<const Eigen::Vector2f> points) {
  const ScanInformation info =
      scan_information(fitness.distance(), points, pose, fitness.config().truncate_m);
  const Eigen::Vector3d prior = prior_variance_of(fitness);
  const std::optional<PoseCovariance> laplace = laplace_covariance(info, prior);
  if (!laplace) return std::nullopt;
  const double max_variance = fitness.space() != nullptr ? prior.maxCoeff() : kUnboundedVariance;
  const Eigen::Matrix3d keep = seen_projection(info.unit_information);
  return checked_against_the_fitness(fitness, pose, *laplace, keep * info.curvature * keep,
                                     max_variance);
}

PoseCovariance checked_against_the_fitness(const ScanFitness& fitness, const Pose2& pose,
                                           const PoseCovariance& laplace,
                                           const Eigen::Matrix3d& curvature, double max_variance) {
  // The curvature says how fast the summed distances grow around the minimum: by
  // s^T C s / 2 for a step s (E|r + d| - E|r| = d^2 / (2 a) for residuals uniform
  // in [-a, a]; (a / 2) k^2 at k sigma along an axis when every point has scale a). Where the
  // scan's own cost grows slower on either side, the scan cannot tell the pose from
  // one k sigma away there: an L1 cost can be flat on one side of its minimum and
  // steep on the other (office, 270 deg laser, +-5 %: the approximation, from the
  // near walls' small residuals, claimed 1.4 cm where the cost was flat over 12 cm
  // and the fix was 15.4 cm off), or the pose is short of the minimum. That axis gets the variance
  // the cost's growth says, never less than the Laplace one.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(laplace);
  const double n = static_cast<double>(fitness.point_count());
  const double at_pose = fitness.evaluate(pose);
  if (!std::isfinite(at_pose) || !(n > 0.0)) return laplace;
  double farthest_m = 0.0;
  for (const Eigen::Vector2f& p : fitness.points()) {
    farthest_m = std::max(farthest_m, static_cast<double>(p.norm()));
  }
  Eigen::Vector3d variances = eigen.eigenvalues();
  for (int k = 0; k < 3; ++k) {
    const double variance = variances(k);
    if (!(variance > 0.0) || variance >= kUnseenVariance) continue;  // unseen: the prior's
    const Eigen::Vector3d step = kProbeSigmas * std::sqrt(variance) * eigen.eigenvectors().col(k);
    if (step.head<2>().norm() + farthest_m * std::abs(step(2)) < kMinProbeDisplacementM) continue;
    const double predicted = 0.5 * step.dot(curvature * step);
    // The slower side: a match is a minimum of the cost, and the scan cannot tell
    // it from any pose the cost barely grows to.
    double grown = std::numeric_limits<double>::infinity();
    for (const double sign : {1.0, -1.0}) {
      const Pose2 probe(pose.x + sign * step(0), pose.y + sign * step(1),
                        pose.theta + sign * step(2));
      grown = std::min(grown, n * (fitness.evaluate(probe) - at_pose));
    }
    if (!(predicted > 0.0) || grown >= predicted) continue;
    variances(k) = grown > 0.0 ? std::min(variance * predicted / grown, max_variance)
                               : std::max(variance, max_variance);
  }
  const PoseCovariance c =
      eigen.eigenvectors() * variances.asDiagonal() * eigen.eigenvectors().transpose();
  return 0.5 * (c + c.transpose());
}

std::optional<TrackedFit> tracked_fit(const ScanFitness& fitness, const Pose2& pose,
                                      const MotionPrior& prior) {
  if (prior.weight_m <= 0.0) return std::nullopt;
  const ScanInformation info =
      scan_information(fitness.distance(), fitness.points(), pose, fitness.config().truncate_m);
  if (info.points < 3) return std::nullopt;
  const Eigen::Matrix3d keep = seen_projection(info.unit_information);
  TrackedFit fit;
  fit.sign_variance = keep * info.unit_information * keep;
  fit.curvature = keep * info.curvature * keep;
  // The prior adds weight_m * (|dt|^2 / sigma_m^2 + dtheta^2 / sigma_rad^2) to the
  // mean over the n points: n x its Hessian.
  const double n = static_cast<double>(fitness.point_count());
  const double position = 2.0 * n * prior.weight_m / (prior.sigma_m * prior.sigma_m);
  const double heading = 2.0 * n * prior.weight_m / (prior.sigma_rad * prior.sigma_rad);
  fit.prior = Eigen::Vector3d(position, position, heading).asDiagonal();
  fit.inverse = (fit.curvature + fit.prior).ldlt().solve(Eigen::Matrix3d::Identity());
  return fit;
}

PoseCovariance TrackedFit::pose_covariance(const PoseCovariance& prediction) const {
  const PoseCovariance c =
      inverse * (sign_variance + prior * prediction * prior) * inverse.transpose();
  return 0.5 * (c + c.transpose());
}

PoseCovariance TrackedFit::correction_covariance(const PoseCovariance& prediction) const {
  const PoseCovariance c =
      inverse * (sign_variance + curvature * prediction * curvature) * inverse.transpose();
  return 0.5 * (c + c.transpose());
}

void attach_scan_covariance(const ScanFitness& fitness, LocalizationResult* result) {
  if (result->has_pose && !result->covariance) {
    result->covariance = scan_pose_covariance(fitness, result->pose);
  }
  for (PoseHypothesis& h : result->hypotheses) {
    h.covariance = scan_pose_covariance(fitness, h.pose).value_or(PoseCovariance::Zero());
  }
}

std::optional<PoseCovariance> weighted_pose_covariance(std::span<const Pose2> poses,
                                                       std::span<const double> weights,
                                                       const Pose2& mean) {
  PoseCovariance sum = PoseCovariance::Zero();
  double total = 0.0;
  const size_t n = std::min(poses.size(), weights.size());
  for (size_t i = 0; i < n; ++i) {
    const double w = weights[i];
    if (!(w > 0.0)) continue;
    const Eigen::Vector3d e(poses[i].x - mean.x, poses[i].y - mean.y,
                            angle_diff(poses[i].theta, mean.theta));
    sum += w * e * e.transpose();
    total += w;
  }
  if (!(total > 0.0)) return std::nullopt;
  return PoseCovariance(sum / total);
}

PoseCovariance propagate_covariance(const PoseCovariance& covariance, const Pose2& pose,
                                    const Pose2& delta, const OdometryNoise& noise) {
  const double c = std::cos(pose.theta);
  const double s = std::sin(pose.theta);
  // d (pose * delta) / d pose.
  Eigen::Matrix3d f = Eigen::Matrix3d::Identity();
  f(0, 2) = -s * delta.x - c * delta.y;
  f(1, 2) = c * delta.x - s * delta.y;
  // The motion as rot1, trans, rot2 (odometry_motion_model.h) and its noise there.
  const double trans = std::hypot(delta.x, delta.y);
  const double rot1 = trans < 0.01 ? 0.0 : std::atan2(delta.y, delta.x);
  const double rot2 = angle_diff(delta.theta, rot1);
  const double r1 = std::min(std::abs(rot1), std::abs(angle_diff(kPi, rot1)));
  const double r2 = std::min(std::abs(rot2), std::abs(angle_diff(kPi, rot2)));
  const Eigen::Vector3d motion_variance(
      noise.alpha1 * r1 * r1 + noise.alpha2 * trans * trans,
      noise.alpha3 * trans * trans + noise.alpha4 * (r1 * r1 + r2 * r2),
      noise.alpha1 * r2 * r2 + noise.alpha2 * trans * trans);
  // d delta / d (rot1, trans, rot2) in the robot frame, then into the map frame.
  Eigen::Matrix3d g;
  g << -trans * std::sin(rot1), std::cos(rot1), 0.0,  //
      trans * std::cos(rot1), std::sin(rot1), 0.0,    //
      1.0, 0.0, 1.0;
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  rotation.topLeftCorner<2, 2>() << c, -s, s, c;
  const Eigen::Matrix3d gm = rotation * g;
  const PoseCovariance out =
      f * covariance * f.transpose() + gm * motion_variance.asDiagonal() * gm.transpose();
  return 0.5 * (out + out.transpose());
}

}  // namespace psoloc
