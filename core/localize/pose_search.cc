#include "core/localize/pose_search.h"

#include <algorithm>

#include "core/localize/local_refinement.h"

namespace psoloc {

PoseSearch::PoseSearch(const Optimizer& optimizer, const SearchSpace& space,
                       const LocalizerConfig& config)
    : optimizer_(optimizer), space_(space), config_(config) {}

PoseSearchResult PoseSearch::search(const ScanFitness& fitness,
                                    const std::optional<SearchWindow>& window, uint64_t seed,
                                    const MotionPrior* prior) const {
  const auto [lo, hi] = space_.bounds();
  OptimizationProblem problem;
  problem.box.lower = Eigen::Vector3d(lo.x(), lo.y(), -kPi);
  problem.box.upper = Eigen::Vector3d(hi.x(), hi.y(), kPi);
  problem.box.periodic = {false, false, true};
  if (window) {
    // The window is clipped to the free space's bounds; heading stays periodic
    // unless the window is narrower than a full turn.
    const Pose2& c = window->center;
    problem.box.lower.head<2>() = Eigen::Vector2d(std::max(lo.x(), c.x - window->half_width_m),
                                                  std::max(lo.y(), c.y - window->half_width_m));
    problem.box.upper.head<2>() = Eigen::Vector2d(std::min(hi.x(), c.x + window->half_width_m),
                                                  std::min(hi.y(), c.y + window->half_width_m));
    if (window->half_width_rad > 0.0 && window->half_width_rad < kPi) {
      problem.box.lower(2) = c.theta - window->half_width_rad;
      problem.box.upper(2) = c.theta + window->half_width_rad;
      problem.box.periodic[2] = false;
    }
    for (int d = 0; d < 2; ++d) {
      if (problem.box.upper(d) <= problem.box.lower(d)) {
        // Prediction outside the free space: fall back to a box around it.
        problem.box.lower(d) = (d == 0 ? c.x : c.y) - window->half_width_m;
        problem.box.upper(d) = (d == 0 ? c.x : c.y) + window->half_width_m;
      }
    }
  } else {
    // Global search: particles start only in free space (never outside the building).
    problem.sample_initial = [this](Rng& rng, Eigen::Ref<Eigen::VectorXd> position) {
      const Eigen::Vector2d p = space_.sample(rng);
      position(0) = p.x();
      position(1) = p.y();
      position(2) = rng.uniform(-kPi, kPi);
    };
  }
  problem.objective = [&fitness, prior](const Eigen::Ref<const Eigen::MatrixXd>& positions,
                                        std::span<double> out) {
    for (Eigen::Index k = 0; k < positions.cols(); ++k) {
      const Pose2 pose(positions(0, k), positions(1, k), positions(2, k));
      out[static_cast<size_t>(k)] =
          fitness.evaluate(pose) + (prior != nullptr ? prior->penalty(pose) : 0.0);
    }
  };

  PoseSearchResult result;
  result.run = optimizer_.minimize(problem, seed);
  result.evaluations = result.run.evaluations;
  result.hypotheses = distinct_minima(
      result.run, std::max(1, config_.alm.hypotheses), config_.alm.hypothesis_separation_m,
      config_.alm.hypothesis_separation_rad, config_.alm.hypothesis_fitness_margin_m);
  if (config_.refinement.iterations > 0) {
    for (Hypothesis& h : result.hypotheses) {
      h = refine_pose(fitness, h, config_.refinement, &result.evaluations, prior);
    }
    std::stable_sort(
        result.hypotheses.begin(), result.hypotheses.end(),
        [](const Hypothesis& a, const Hypothesis& b) { return a.fitness < b.fitness; });
  }
  return result;
}

}  // namespace psoloc
