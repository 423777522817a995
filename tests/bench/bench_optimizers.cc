// One full optimizer run (Table 1: NP = 70, Ni = 100, D = 3) per benchmark
// iteration, on a trivial objective (the optimizer's own overhead) and on a
// synthetic 33-beam objective with the cost shape of Eq. (3). The issue's
// budget: PSO <= 1 ms per run with 33 beams, GA and GEO <= 3x PSO.

#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <numbers>
#include <span>

#include "core/optimize/optimizer.h"
#include "core/optimize/optimizer_config.h"

namespace psoloc {
namespace {

constexpr int kBeams = 33;

SearchBox pose_box() {
  return SearchBox{Eigen::Vector3d(0.0, 0.0, -std::numbers::pi),
                   Eigen::Vector3d(4.0, 3.2, std::numbers::pi),
                   {false, false, true}};
}

// Sum of squares: almost free, so the time is the optimizer's own.
void trivial_objective(const Eigen::Ref<const Eigen::MatrixXd>& positions,
                       std::span<double> fitness) {
  for (Eigen::Index i = 0; i < positions.cols(); ++i) {
    fitness[static_cast<size_t>(i)] = positions.col(i).squaredNorm();
  }
}

// Per particle: one sincos of the heading, then for each of 33 beams the beam
// direction by rotation and |projection - measured range|, like a scan matched
// against a pose. The beams span 44 deg (the paper's FOV).
struct BeamObjective {
  std::array<double, kBeams> cos_beam{};
  std::array<double, kBeams> sin_beam{};
  std::array<double, kBeams> range{};

  BeamObjective() {
    for (int k = 0; k < kBeams; ++k) {
      const double angle = (-22.0 + 44.0 * k / (kBeams - 1)) * std::numbers::pi / 180.0;
      cos_beam[k] = std::cos(angle);
      sin_beam[k] = std::sin(angle);
      range[k] = 1.0 + 0.05 * k;
    }
  }
  void operator()(const Eigen::Ref<const Eigen::MatrixXd>& positions,
                  std::span<double> fitness) const {
    for (Eigen::Index i = 0; i < positions.cols(); ++i) {
      const double x = positions(0, i);
      const double y = positions(1, i);
      const double c = std::cos(positions(2, i));
      const double s = std::sin(positions(2, i));
      double sum = 0.0;
      for (int k = 0; k < kBeams; ++k) {
        const double dx = c * cos_beam[k] - s * sin_beam[k];
        const double dy = s * cos_beam[k] + c * sin_beam[k];
        sum += std::abs(x * dx + y * dy - range[k]);
      }
      fitness[static_cast<size_t>(i)] = sum;
    }
  }
};

void run(benchmark::State& state, OptimizerKind kind, const BatchObjective& objective) {
  OptimizerConfig config;  // Table 1 defaults
  config.kind = kind;
  auto optimizer = make_optimizer(config);
  if (!optimizer.ok()) {
    state.SkipWithError(optimizer.error().c_str());
    return;
  }
  const OptimizationProblem problem{pose_box(), objective, nullptr};
  uint64_t seed = 1;
  int64_t evaluations = 0;
  for (auto _ : state) {
    OptimizationResult result = (*optimizer)->minimize(problem, seed++);
    evaluations += result.evaluations;
    benchmark::DoNotOptimize(result.best_fitness);
  }
  state.counters["evals_per_run"] = benchmark::Counter(static_cast<double>(evaluations) /
                                                       static_cast<double>(state.iterations()));
}

void BM_OptimizerOverhead(benchmark::State& state) {
  run(state, static_cast<OptimizerKind>(state.range(0)), trivial_objective);
}
void BM_OptimizerBeams33(benchmark::State& state) {
  run(state, static_cast<OptimizerKind>(state.range(0)), BeamObjective{});
}
// The objective alone for the same 7070 evaluations, to separate its share.
void BM_BeamObjectiveAlone(benchmark::State& state) {
  const BeamObjective objective;
  Eigen::MatrixXd positions(3, 70);
  positions.row(0).setLinSpaced(0.1, 3.9);
  positions.row(1).setLinSpaced(0.1, 3.1);
  positions.row(2).setLinSpaced(-3.0, 3.0);
  std::array<double, 70> fitness{};
  for (auto _ : state) {
    for (int call = 0; call < 101; ++call) objective(positions, fitness);
    benchmark::DoNotOptimize(fitness.data());
  }
}

constexpr auto kPso = static_cast<int64_t>(OptimizerKind::kPso);
constexpr auto kGa = static_cast<int64_t>(OptimizerKind::kGa);
constexpr auto kGeo = static_cast<int64_t>(OptimizerKind::kGeo);

BENCHMARK(BM_OptimizerOverhead)
    ->ArgName("pso0_ga1_geo2")
    ->Arg(kPso)
    ->Arg(kGa)
    ->Arg(kGeo)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_OptimizerBeams33)
    ->ArgName("pso0_ga1_geo2")
    ->Arg(kPso)
    ->Arg(kGa)
    ->Arg(kGeo)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_BeamObjectiveAlone)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace psoloc
