#include "core/localize/global_search.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_set>

#include "core/localize/local_refinement.h"

namespace psoloc {
namespace {

// Seed de-duplication bins: one seed per cell of this size.
constexpr double kSeedBinM = 0.5;
constexpr double kSeedBinRad = 0.3490658503988659;  // 20 deg

struct Seed {
  Pose2 pose;
  double fitness = 0.0;
};

int64_t seed_bin(const Pose2& p) {
  const auto x = static_cast<int64_t>(std::floor(p.x / kSeedBinM));
  const auto y = static_cast<int64_t>(std::floor(p.y / kSeedBinM));
  const auto t = static_cast<int64_t>(std::floor((p.theta + kPi) / kSeedBinRad));
  return (x * 1'000'003 + y) * 64 + t;
}

// Step 1: the best distinct free-space poses.
std::vector<Seed> free_space_seeds(const ScanFitness& fitness, const SearchSpace& space,
                                   const GlobalSearchConfig& config, const PoseSampler& sampler,
                                   Rng& rng, int64_t* evaluations) {
  std::vector<Seed> samples;
  samples.reserve(static_cast<size_t>(config.seed_samples));
  // A sampler's region may reach out of the free space: a bounded number of draws.
  const int draws = sampler ? 4 * config.seed_samples : config.seed_samples;
  for (int i = 0; i < draws && static_cast<int>(samples.size()) < config.seed_samples; ++i) {
    Seed s;
    if (sampler) {
      s.pose = sampler(rng);
      if (!space.contains(s.pose.translation())) continue;
    } else {
      const Eigen::Vector2d p = space.sample(rng);
      s.pose = Pose2(p.x(), p.y(), rng.uniform(-kPi, kPi));
    }
    s.fitness = fitness.evaluate(s.pose);
    samples.push_back(s);
  }
  *evaluations += static_cast<int64_t>(samples.size());
  std::sort(samples.begin(), samples.end(),
            [](const Seed& a, const Seed& b) { return a.fitness < b.fitness; });
  std::vector<Seed> kept;
  std::unordered_set<int64_t> bins;
  for (const Seed& s : samples) {
    if (static_cast<int>(kept.size()) >= config.seeds) break;
    if (!std::isfinite(s.fitness)) break;
    if (bins.insert(seed_bin(s.pose)).second) kept.push_back(s);
  }
  return kept;
}

}  // namespace

GlobalSearchResult global_search(const ScanFitness& search_fitness,
                                 const ScanFitness& refine_fitness, const SearchSpace& space,
                                 const Optimizer& pso, const GlobalSearchConfig& config,
                                 uint64_t seed, const PoseSampler& sampler) {
  GlobalSearchResult result;
  if (search_fitness.point_count() == 0 || refine_fitness.point_count() == 0) return result;
  Rng rng(seed);
  const std::vector<Seed> seeds =
      free_space_seeds(search_fitness, space, config, sampler, rng, &result.evaluations);
  if (seeds.empty()) return result;

  // Step 2: the swarm starts on the seeds, copies_per_seed adjacent particles each.
  const auto [lo, hi] = space.bounds();
  OptimizationProblem problem;
  problem.box.lower = Eigen::Vector3d(lo.x(), lo.y(), -kPi);
  problem.box.upper = Eigen::Vector3d(hi.x(), hi.y(), kPi);
  problem.box.periodic = {false, false, true};
  size_t next = 0;
  const auto copies = static_cast<size_t>(config.copies_per_seed);
  problem.sample_initial = [&](Rng& r, Eigen::Ref<Eigen::VectorXd> position) {
    const Seed& s = seeds[(next / copies) % seeds.size()];
    const bool original = next % copies == 0;
    ++next;
    position(0) = s.pose.x + (original ? 0.0 : r.normal(0.0, config.seed_jitter_m));
    position(1) = s.pose.y + (original ? 0.0 : r.normal(0.0, config.seed_jitter_m));
    position(2) =
        normalize_angle(s.pose.theta + (original ? 0.0 : r.normal(0.0, config.seed_jitter_rad)));
  };
  problem.objective = [&search_fitness](const Eigen::Ref<const Eigen::MatrixXd>& positions,
                                        std::span<double> out) {
    for (Eigen::Index k = 0; k < positions.cols(); ++k) {
      out[static_cast<size_t>(k)] =
          search_fitness.evaluate(Pose2(positions(0, k), positions(1, k), positions(2, k)));
    }
  };
  const OptimizationResult run = pso.minimize(problem, rng.derive_seed());
  result.evaluations += run.evaluations;
  if (run.best.size() != 3) return result;  // invalid problem: nothing found

  // Step 3: distinct minima (any fitness: the tracker judges them), refined.
  result.hypotheses =
      distinct_minima(run, config.new_hypotheses_per_search, config.separation_m,
                      config.separation_rad, std::numeric_limits<double>::infinity());
  RefinementConfig refinement;
  refinement.iterations = config.refine_iterations;
  refinement.initial_step_m = 0.05;
  refinement.initial_step_rad = 0.02;
  for (Hypothesis& h : result.hypotheses) {
    h.fitness = refine_fitness.evaluate(h.pose);
    ++result.evaluations;
    h = refine_pose(refine_fitness, h, refinement, &result.evaluations);
  }
  std::stable_sort(result.hypotheses.begin(), result.hypotheses.end(),
                   [](const Hypothesis& a, const Hypothesis& b) { return a.fitness < b.fitness; });
  return result;
}

Result<std::unique_ptr<Optimizer>> make_global_optimizer(const OptimizerConfig& base,
                                                         const GlobalSearchConfig& config,
                                                         const SearchSpace& space) {
  OptimizerConfig swarm = base;
  swarm.kind = OptimizerKind::kPso;
  swarm.pso.population = config.seeds * config.copies_per_seed;
  swarm.stopping.max_iterations = std::max(1, config.iterations);
  swarm.stopping.stall_iterations = 0;
  const auto [lo, hi] = space.bounds();
  const double side_m = std::max({hi.x() - lo.x(), hi.y() - lo.y(), 1e-6});
  swarm.pso.max_velocity_fraction = std::min(1.0, config.max_velocity_m / side_m);
  return make_optimizer(swarm);
}

}  // namespace psoloc
