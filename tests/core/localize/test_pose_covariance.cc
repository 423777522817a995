#include "core/localize/pose_covariance.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/common/random.h"
#include "core/geometry/angle.h"
#include "core/localize/local_refinement.h"
#include "core/localize/localizer_config.h"
#include "core/localize/motion_prior.h"
#include "core/localize/odometry_noise_scale.h"

namespace psoloc {
namespace {

// d(q) = sqrt(q^T A q): d^2 / 2 is the quadratic bowl q^T A q / 2, whose Hessian is A.
class BowlDistance final : public NearestWallDistance {
 public:
  explicit BowlDistance(Eigen::Matrix2d a) : a_(std::move(a)) {}
  double distance(const Eigen::Vector2d& q) const override { return std::sqrt(q.dot(a_ * q)); }

 private:
  Eigen::Matrix2d a_;
};

// Distance to the walls of the box [0, w] x [0, h], inside and outside.
class BoxDistance final : public NearestWallDistance {
 public:
  BoxDistance(double w, double h) : half_(w / 2.0, h / 2.0) {}
  double distance(const Eigen::Vector2d& q) const override {
    const Eigen::Vector2d p = (q - half_).cwiseAbs() - half_;
    const double outside = p.cwiseMax(0.0).norm();
    return outside > 0.0 ? outside : -p.maxCoeff();
  }
  // Range from `origin` along `angle` to the box wall (origin inside).
  double ray(const Eigen::Vector2d& origin, double angle) const {
    const Eigen::Vector2d dir(std::cos(angle), std::sin(angle));
    double t = std::numeric_limits<double>::infinity();
    for (int axis = 0; axis < 2; ++axis) {
      if (std::abs(dir(axis)) < 1e-12) continue;
      const double wall = dir(axis) > 0.0 ? 2.0 * half_(axis) : 0.0;
      t = std::min(t, (wall - origin(axis)) / dir(axis));
    }
    return t;
  }

 private:
  Eigen::Vector2d half_;
};

// A box that is the search space, for the prior.
class BoxSpace final : public SearchSpace {
 public:
  BoxSpace(double w, double h) : high_(w, h) {}
  bool contains(const Eigen::Vector2d& p) const override {
    return p.x() >= 0.0 && p.y() >= 0.0 && p.x() <= high_.x() && p.y() <= high_.y();
  }
  Eigen::Vector2d sample(Rng& rng) const override {
    return {rng.uniform(0.0, high_.x()), rng.uniform(0.0, high_.y())};
  }
  std::pair<Eigen::Vector2d, Eigen::Vector2d> bounds() const override {
    return {Eigen::Vector2d::Zero(), high_};
  }
  double area_m2() const override { return high_.x() * high_.y(); }

 private:
  Eigen::Vector2d high_;
};

// The pattern search the NEES tests refine a match with, to the millimetre.
RefinementConfig fine_refinement() {
  RefinementConfig refinement;
  refinement.iterations = 80;
  refinement.initial_step_m = 0.02;
  refinement.initial_step_rad = 0.02;
  return refinement;
}

// (x, y, theta) of `estimate` - `truth`, the heading wrapped.
Eigen::Vector3d error_vector(const Pose2& estimate, const Pose2& truth) {
  return {estimate.x - truth.x, estimate.y - truth.y, angle_diff(estimate.theta, truth.theta)};
}

Eigen::Matrix<double, 2, 3> point_jacobian(const Eigen::Vector2d& p) {
  Eigen::Matrix<double, 2, 3> j;
  j << 1.0, 0.0, -p.y(), 0.0, 1.0, p.x();
  return j;
}

TEST(PoseCovariance, QuadraticBowlGivesTheInverseHessian) {
  Eigen::Matrix3d hessian;
  hessian << 400.0, 30.0, -5.0, 30.0, 250.0, 12.0, -5.0, 12.0, 90.0;
  const Eigen::Vector3d no_prior =
      Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  const PoseCovariance c = covariance_from_information(hessian, no_prior);
  EXPECT_TRUE(c.isApprox(hessian.inverse(), 1e-12)) << c;
  EXPECT_EQ(c, c.transpose());
}

TEST(PoseCovariance, ScanInformationIsTheBowlsHessianThroughThePointJacobians) {
  // The walls' d^2 / 2 is a known bowl (Hessian A, eigenvalues in [0, 1]); at the
  // identity pose each point adds J^T A J, over its residual scale in the curvature,
  // and the scale is the line fit_residual_scale() draws through (depth, d).
  Eigen::Matrix2d a;
  a << 0.8, 0.1, 0.1, 0.3;
  const BowlDistance distance(a);
  const std::vector<Eigen::Vector2f> points = {
      {0.5F, 0.1F}, {-0.3F, 0.4F}, {0.2F, -0.6F}, {0.7F, 0.7F}, {-0.4F, -0.2F}};
  const ScanInformation info = scan_information(distance, points, Pose2(), 0.0);
  std::vector<double> d;
  std::vector<double> depth;
  for (const Eigen::Vector2f& p : points) {
    const Eigen::Vector2d q = p.cast<double>();
    d.push_back(distance.distance(q));
    depth.push_back(std::sqrt(q.dot(a * q)));  // |n . q| with n n^T = A
  }
  const ResidualScale scale = fit_residual_scale(depth, d);
  Eigen::Matrix3d expected = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d expected_curvature = Eigen::Matrix3d::Zero();
  for (size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector2d q = points[i].cast<double>();
    const Eigen::Matrix3d term = point_jacobian(q).transpose() * a * point_jacobian(q);
    expected += term;
    expected_curvature += term / scale.at(depth[i]);
  }
  EXPECT_EQ(info.points, 5);
  EXPECT_TRUE(info.unit_information.isApprox(expected, 1e-6)) << info.unit_information;
  EXPECT_TRUE(info.curvature.isApprox(expected_curvature, 1e-4)) << info.curvature;
  EXPECT_NEAR(info.residual_scale.at_robot_m, scale.at_robot_m, 1e-6);
  EXPECT_NEAR(info.residual_scale.per_depth, scale.per_depth, 1e-6);
  // Truncated points are outliers: they add nothing.
  EXPECT_LT(scan_information(distance, points, Pose2(), 0.4).points, 5);
}

TEST(PoseCovariance, ResidualScaleFollowsTheDepth) {
  // Residuals uniform in +-(a0 + k depth): the line's scales are a0 and k (1 / g(0)
  // of a uniform is its half-width), and one constant scale when the depth says
  // nothing; a tenth of the points far off (clutter) does not move it much.
  Rng rng(11);
  std::vector<double> depth;
  std::vector<double> residual;
  for (int i = 0; i < 3000; ++i) {
    const double z = rng.uniform(0.2, 6.0);
    depth.push_back(z);
    const double half_width = 0.004 + 0.01 * z;
    residual.push_back(i % 10 == 0 ? rng.uniform(0.0, 0.5)
                                   : std::abs(rng.uniform(-half_width, half_width)));
  }
  const ResidualScale proportional = fit_residual_scale(depth, residual);
  EXPECT_NEAR(proportional.at_robot_m, 0.004, 0.003);
  EXPECT_NEAR(proportional.per_depth, 0.01, 0.002);
  std::vector<double> constant;
  for (size_t i = 0; i < depth.size(); ++i) constant.push_back(std::abs(rng.uniform(-0.02, 0.02)));
  const ResidualScale flat = fit_residual_scale(depth, constant);
  EXPECT_NEAR(flat.at(0.5), 0.02, 0.003);
  EXPECT_NEAR(flat.at(5.0), 0.02, 0.003);
  EXPECT_GE(
      fit_residual_scale(std::vector<double>{1.0, 1.0}, std::vector<double>{0.0, 0.0}).at(1.0),
      1e-3);  // never below the floor
}

// The points of a 360 deg scan from `pose` in the box, ranges scaled by (1 + pct * u)
// with u uniform in [-1, 1] (the paper's Eq. 5 on the range).
std::vector<Eigen::Vector2f> box_scan(const BoxDistance& box, const Pose2& pose, int beams,
                                      double pct, Rng& rng) {
  std::vector<Eigen::Vector2f> points;
  for (int k = 0; k < beams; ++k) {
    const double a = -kPi + 2.0 * kPi * k / beams;
    const double r =
        box.ray(pose.translation(), pose.theta + a) * (1.0 + pct / 100.0 * rng.uniform(-1.0, 1.0));
    points.emplace_back(static_cast<float>(r * std::cos(a)), static_cast<float>(r * std::sin(a)));
  }
  return points;
}

TEST(PoseCovariance, CorridorDirectionIsBoundedByTheSearchSpace) {
  // A long corridor seen only by its side walls: the scan says nothing about x, so
  // x's variance is the uniform prior over the corridor's length.
  const BowlDistance side_walls((Eigen::Matrix2d() << 0.0, 0.0, 0.0, 1.0).finished());
  const std::vector<Eigen::Vector2f> points = {
      {0.3F, 1.0F}, {-0.5F, 1.0F}, {1.2F, -1.0F}, {-1.4F, -1.0F}, {0.8F, 1.0F}};
  const BoxSpace space(40.0, 2.0);
  ScanFitness fitness(side_walls, &space, FitnessConfig{});
  fitness.set_points(points);
  const std::optional<PoseCovariance> c = scan_pose_covariance(fitness, Pose2());
  ASSERT_TRUE(c.has_value());
  EXPECT_NEAR((*c)(0, 0), 40.0 * 40.0 / 12.0, 1e-6 * 40.0 * 40.0);
  EXPECT_LT((*c)(1, 1), 1.0);
}

TEST(PoseCovariance, ADirectionOnePointSeesIsUnseenAndTwoPointsSeeIt) {
  // Side walls (y) seen by every point, and x by one point at a door jamb's corner
  // (n n^T = I there): the search fits that one point exactly whatever the truth,
  // so x is left to the search space; a second point at a corner makes it seen.
  Eigen::Matrix3d side_walls = Eigen::Matrix3d::Zero();
  const Eigen::Matrix2d wall_y = (Eigen::Matrix2d() << 0.0, 0.0, 0.0, 1.0).finished();
  const Eigen::Matrix2d corner = Eigen::Matrix2d::Identity();
  const std::vector<Eigen::Vector2d> on_walls = {
      {0.3, 1.0}, {-0.5, 1.0}, {1.2, -1.0}, {-1.4, -1.0}};
  for (const Eigen::Vector2d& p : on_walls) {
    side_walls += point_jacobian(p).transpose() * wall_y * point_jacobian(p);
  }
  const Eigen::Vector2d jamb(2.2, 1.0);
  const Eigen::Matrix3d one_jamb =
      side_walls + point_jacobian(jamb).transpose() * corner * point_jacobian(jamb);
  const Eigen::Matrix3d seen_once = seen_information(one_jamb);
  EXPECT_NEAR(seen_once(0, 0), 0.0, 1e-12) << seen_once;
  EXPECT_NEAR(seen_once(0, 1), 0.0, 1e-12) << seen_once;
  EXPECT_NEAR(seen_once(0, 2), 0.0, 1e-12) << seen_once;
  EXPECT_GT(seen_once(1, 1), 3.0);  // the side walls still say where y is
  const Eigen::Vector2d second_jamb(-2.0, -1.0);
  const Eigen::Matrix3d two_jambs =
      one_jamb + point_jacobian(second_jamb).transpose() * corner * point_jacobian(second_jamb);
  EXPECT_TRUE(seen_information(two_jambs).isApprox(two_jambs, 1e-12));
}

TEST(PoseCovariance, TooFewWallPointsGiveNone) {
  const BoxDistance box(4.0, 3.0);
  ScanFitness fitness(box, nullptr, FitnessConfig{});
  fitness.set_points({{1.0F, 0.0F}, {0.0F, 1.0F}});
  EXPECT_FALSE(scan_pose_covariance(fitness, Pose2(2.0, 1.5, 0.0)).has_value());
}

TEST(PoseCovariance, EqThreeFitInABoxIsConsistent) {
  // The L1 fit of Eq. (3) on noisy scans of a box: over many scans the normalized
  // estimation error squared averages about 3 (three degrees of freedom) when the
  // covariance is right. Fails if the scale ignores the L1 fit (NEES ~ 9 for uniform
  // noise with the least-squares sigma) or the Jacobian is wrong. Checking it against
  // the cost (match_pose_covariance) must keep it consistent and widen it little: the
  // slower of two sides is below the approximation about half the time, by a little.
  const BoxDistance box(4.0, 3.2);
  const BoxSpace space(4.0, 3.2);
  Rng rng(7);
  const RefinementConfig refinement = fine_refinement();
  double nees_sum = 0.0;
  double checked_nees_sum = 0.0;
  double widening_sum = 0.0;
  const int trials = 300;
  for (int trial = 0; trial < trials; ++trial) {
    const Pose2 truth(rng.uniform(1.0, 3.0), rng.uniform(0.8, 2.4), rng.uniform(-kPi, kPi));
    ScanFitness fitness(box, &space, FitnessConfig{});
    fitness.set_points(box_scan(box, truth, 90, 2.0, rng));
    // From a few centimetres off, as the optimizer's best would be.
    const Pose2 start(truth.x + rng.uniform(-0.03, 0.03), truth.y + rng.uniform(-0.03, 0.03),
                      normalize_angle(truth.theta + rng.uniform(-0.03, 0.03)));
    int64_t evaluations = 0;
    const Hypothesis fit =
        refine_pose(fitness, {start, fitness.evaluate(start)}, refinement, &evaluations);
    const std::optional<PoseCovariance> c = scan_pose_covariance(fitness, fit.pose);
    const std::optional<PoseCovariance> checked = match_pose_covariance(fitness, fit.pose);
    ASSERT_TRUE(c.has_value() && checked.has_value());
    const Eigen::Vector3d e = error_vector(fit.pose, truth);
    nees_sum += e.dot(c->inverse() * e);
    checked_nees_sum += e.dot(checked->inverse() * e);
    widening_sum += std::sqrt(checked->determinant() / c->determinant());
  }
  const double mean_nees = nees_sum / trials;
  const double checked_nees = checked_nees_sum / trials;
  const double mean_widening = widening_sum / trials;
  RecordProperty("mean_nees", std::to_string(mean_nees));
  RecordProperty("checked_mean_nees", std::to_string(checked_nees));
  RecordProperty("mean_widening", std::to_string(mean_widening));
  EXPECT_GT(mean_nees, 2.0);
  EXPECT_LT(mean_nees, 4.5);
  EXPECT_GT(checked_nees, 2.0);
  EXPECT_LT(checked_nees, 4.5);
  EXPECT_GE(mean_widening, 1.0);
  EXPECT_LT(mean_widening, 2.0);
}

TEST(PoseCovariance, ACorridorSeenAlongByFarWallsIsConsistent) {
  // A 12 x 2 m corridor, the robot 0.3 m from one side wall, ranges scaled by
  // (1 + 1 % u) (Eq. 5): the near wall's points scatter by millimetres and are most
  // of the scan, so one residual scale from all points is theirs; along the corridor
  // only the end walls, 3-9 m off, see the pose, and scatter by centimetres. With
  // that one scale the along-corridor sigma was 4-8x too small (office, single 270
  // deg laser, +-1 %, random path: NEES 28 over 161 scans, 23 of it along the
  // corridor); each point's scale from its depth makes the fit consistent.
  const BoxDistance corridor(12.0, 2.0);
  const BoxSpace space(12.0, 2.0);
  Rng rng(5);
  const RefinementConfig refinement = fine_refinement();
  double nees_sum = 0.0;
  double along_sum = 0.0;
  const int trials = 300;
  for (int trial = 0; trial < trials; ++trial) {
    const Pose2 truth(rng.uniform(3.0, 9.0), rng.uniform(0.3, 0.35), rng.uniform(-0.3, 0.3));
    ScanFitness fitness(corridor, &space, FitnessConfig{});
    fitness.set_points(box_scan(corridor, truth, 90, 1.0, rng));
    const Pose2 start(truth.x + rng.uniform(-0.01, 0.01), truth.y + rng.uniform(-0.005, 0.005),
                      normalize_angle(truth.theta + rng.uniform(-0.005, 0.005)));
    int64_t evaluations = 0;
    const Hypothesis fit =
        refine_pose(fitness, {start, fitness.evaluate(start)}, refinement, &evaluations);
    const std::optional<PoseCovariance> c = scan_pose_covariance(fitness, fit.pose);
    ASSERT_TRUE(c.has_value());
    const Eigen::Vector3d e = error_vector(fit.pose, truth);
    nees_sum += e.dot(c->inverse() * e);
    along_sum += e.x() * e.x() / (*c)(0, 0);
  }
  const double mean_nees = nees_sum / trials;
  const double mean_along = along_sum / trials;
  RecordProperty("mean_nees", std::to_string(mean_nees));
  RecordProperty("mean_along_corridor", std::to_string(mean_along));
  EXPECT_GT(mean_nees, 2.0);
  EXPECT_LT(mean_nees, 4.5);
  EXPECT_LT(mean_along, 2.0);  // one degree of freedom: 1 is right
}

// A corridor tracker as AlmLocalizer's: Eq. (3) + a motion prior around the last
// pose moved by odometry that has `odometry`'s error, the tracked covariance moved
// on with the noise `model` scaled as OdometryNoiseScale measures. Mean NEES after
// the first ten scans of each run, of the scan's own covariance and the tracked one.
struct TrackedNees {
  double scan = 0.0;
  double tracked = 0.0;
  double last_scale = 0.0;  // the scale of the last run's last scan
};

TrackedNees track_a_corridor(const OdometryNoise& odometry, const OdometryNoise& model,
                             bool measure_scale) {
  const BoxDistance corridor(12.0, 2.0);
  const BoxSpace space(12.0, 2.0);
  Rng rng(9);
  const RefinementConfig refinement = fine_refinement();
  const Pose2 step(0.1, 0.0, 0.0);
  TrackedNees out;
  int count = 0;
  for (int run = 0; run < 10; ++run) {
    Pose2 truth(2.5, rng.uniform(0.3, 0.35), 0.0);
    Pose2 estimate = truth;
    std::optional<PoseCovariance> covariance;
    OdometryNoiseScale scale;
    for (int scan = 0; scan < 60; ++scan) {
      const Pose2 previous = estimate;
      truth = truth * step;
      const Pose2 odometry_step = sample_odometry_motion(Pose2(), step, odometry, rng);
      ScanFitness fitness(corridor, &space, FitnessConfig{});
      fitness.set_points(box_scan(corridor, truth, 90, 1.0, rng));
      const MotionPrior prior{previous * odometry_step, 0.003, 0.05, 0.05};
      int64_t evaluations = 0;
      const Pose2 start = prior.prediction;
      estimate = refine_pose(fitness, {start, fitness.evaluate(start) + prior.penalty(start)},
                             refinement, &evaluations, &prior)
                     .pose;
      const std::optional<PoseCovariance> scan_only = scan_pose_covariance(fitness, estimate);
      const std::optional<TrackedFit> fit = tracked_fit(fitness, estimate, prior);
      if (!scan_only || !fit) {
        ADD_FAILURE() << "no covariance at run " << run << " scan " << scan;
        return out;
      }
      if (covariance) {
        const PoseCovariance moved = propagate_covariance(*covariance, previous, odometry_step,
                                                          OdometryNoise{0.0, 0.0, 0.0, 0.0});
        const PoseCovariance noise =
            propagate_covariance(PoseCovariance::Zero(), previous, odometry_step, model);
        const Eigen::Vector3d correction = error_vector(estimate, prior.prediction);
        const double without_noise = fit->correction_covariance(moved).trace();
        scale.add(correction.squaredNorm(), without_noise,
                  fit->correction_covariance(moved + noise).trace() - without_noise);
        const double k = measure_scale ? scale.scale() : 1.0;
        covariance = fit->pose_covariance(moved + k * noise);
      } else {
        covariance = scan_only;
      }
      out.last_scale = scale.scale();
      if (scan < 10) continue;  // past the start, where the prior knew nothing yet
      const Eigen::Vector3d e = error_vector(estimate, truth);
      out.scan += e.dot(scan_only->inverse() * e);
      out.tracked += e.dot(covariance->inverse() * e);
      ++count;
    }
  }
  out.scan /= count;
  out.tracked /= count;
  return out;
}

TEST(PoseCovariance, ATrackedPoseCarriesItsMotionPriorWithTheOdometryNoiseItsCorrectionsShow) {
  // Along the corridor the end walls see the pose poorly and the prior averages
  // the scans, so the pose is better than its scan's covariance says (NEES below 2,
  // as the default's tracked poses on the hand paths: 2.0). Carrying the prediction
  // with the model's full noise (amcl's 0.2, ~20x this odometry's variance) is wider
  // still; with the share of it the corrections show, the tracked covariance is
  // consistent, for a slipping odometry and for an exact one.
  const OdometryNoise model;  // mcl.alpha1-4's defaults
  const OdometryNoise slipping{1.3e-3, 4e-4, 5e-4, 1e-4};
  const TrackedNees full = track_a_corridor(slipping, model, false);
  const TrackedNees measured = track_a_corridor(slipping, model, true);
  const TrackedNees exact = track_a_corridor(OdometryNoise{0.0, 0.0, 0.0, 0.0}, model, true);
  RecordProperty("scan_nees", std::to_string(measured.scan));
  RecordProperty("full_model_nees", std::to_string(full.tracked));
  RecordProperty("measured_nees", std::to_string(measured.tracked));
  RecordProperty("measured_scale", std::to_string(measured.last_scale));
  RecordProperty("exact_odometry_nees", std::to_string(exact.tracked));
  EXPECT_LT(measured.scan, 2.0);
  EXPECT_LT(full.tracked, 2.0);
  EXPECT_LT(measured.last_scale, 0.1);
  EXPECT_GT(measured.tracked, 2.0);
  EXPECT_LT(measured.tracked, 4.5);
  EXPECT_GT(exact.tracked, 2.0);
  EXPECT_LT(exact.tracked, 4.5);
}

TEST(PoseCovariance, ATrackedFitWithoutAPriorIsNone) {
  const BoxDistance corridor(12.0, 2.0);
  const BoxSpace space(12.0, 2.0);
  Rng rng(9);
  const Pose2 pose(6.0, 0.3, 0.1);
  ScanFitness fitness(corridor, &space, FitnessConfig{});
  fitness.set_points(box_scan(corridor, pose, 90, 1.0, rng));
  EXPECT_FALSE(tracked_fit(fitness, pose, MotionPrior{pose, 0.0, 0.05, 0.05}).has_value());
  EXPECT_TRUE(tracked_fit(fitness, pose, MotionPrior{pose, 0.003, 0.05, 0.05}).has_value());
}

TEST(PoseCovariance, AnAxisTheCostIsFlatAlongIsWidenedAndTheOthersKept) {
  // A corridor seen only by its side walls, and a Laplace covariance that claims
  // 1 cm along it: moving along the corridor costs nothing, so that axis gets the
  // largest variance allowed; across it and in heading the cost grows faster than
  // the claim needs, and those stay.
  const BoxDistance corridor(40.0, 2.0);
  const BoxSpace space(40.0, 2.0);
  ScanFitness fitness(corridor, &space, FitnessConfig{});
  fitness.set_points({{0.3F, 1.0F}, {-0.5F, 1.0F}, {1.2F, -1.0F}, {-1.4F, -1.0F}, {0.8F, 1.0F}});
  const Pose2 match(20.0, 1.0, 0.0);
  const PoseCovariance laplace = Eigen::Vector3d(1e-4, 1e-4, 1e-4).asDiagonal();
  // The curvature such a claim comes from with one residual scale of 1 cm: a C^-1.
  const Eigen::Matrix3d curvature = 0.01 * laplace.inverse();
  const double max_variance = 40.0 * 40.0 / 12.0;
  const PoseCovariance checked =
      checked_against_the_fitness(fitness, match, laplace, curvature, max_variance);
  EXPECT_NEAR(checked(0, 0), max_variance, 1e-9 * max_variance);
  EXPECT_NEAR(checked(1, 1), 1e-4, 1e-12);
  EXPECT_NEAR(checked(2, 2), 1e-4, 1e-12);
}

TEST(PoseCovariance, WeightedSpreadOfSamplesWrapsTheHeading) {
  // Samples of a known Gaussian around a heading of pi: the differences wrap.
  Rng rng(3);
  const Pose2 mean(1.0, -2.0, kPi - 0.01);
  std::vector<Pose2> poses;
  std::vector<double> weights;
  for (int i = 0; i < 20000; ++i) {
    poses.emplace_back(mean.x + rng.normal(0.0, 0.2), mean.y + rng.normal(0.0, 0.1),
                       normalize_angle(mean.theta + rng.normal(0.0, 0.05)));
    weights.push_back(1.0);
  }
  const std::optional<PoseCovariance> c = weighted_pose_covariance(poses, weights, mean);
  ASSERT_TRUE(c.has_value());
  EXPECT_NEAR((*c)(0, 0), 0.04, 0.002);
  EXPECT_NEAR((*c)(1, 1), 0.01, 0.0005);
  EXPECT_NEAR((*c)(2, 2), 0.0025, 0.0002);
  EXPECT_NEAR((*c)(0, 1), 0.0, 0.001);
  EXPECT_FALSE(weighted_pose_covariance(poses, std::vector<double>(poses.size(), 0.0), mean));
}

TEST(PoseCovariance, DeadReckoningGrowsWithMotion) {
  OdometryNoise noise{0.0, 0.0, 0.01, 0.0};  // translation noise from translation only
  PoseCovariance c = PoseCovariance::Zero();
  Pose2 pose(0.0, 0.0, kPi / 2.0);  // facing +y
  for (int step = 0; step < 10; ++step) {
    c = propagate_covariance(c, pose, Pose2(0.1, 0.0, 0.0), noise);
    pose = pose * Pose2(0.1, 0.0, 0.0);
  }
  // Ten independent steps of variance 0.01 * 0.1^2 along the heading (+y).
  EXPECT_NEAR(c(1, 1), 10 * 0.01 * 0.01, 1e-12);
  EXPECT_NEAR(c(0, 0), 0.0, 1e-12);
  // A heading uncertainty turns into a lateral one as the robot drives on.
  PoseCovariance turned = PoseCovariance::Zero();
  turned(2, 2) = 0.01;
  const PoseCovariance moved =
      propagate_covariance(turned, Pose2(), Pose2(1.0, 0.0, 0.0), OdometryNoise{0, 0, 0, 0});
  EXPECT_NEAR(moved(1, 1), 0.01, 1e-12);
  EXPECT_NEAR(moved(1, 2), 0.01, 1e-12);
}

}  // namespace
}  // namespace psoloc
