// Localization benchmarks on the bundled workspace with Pepper's three lasers.
// Targets (issue 2), median on one core of the project machine:
//   BM_PsoRun/33 beams (NP 70, Ni 100)     <= 1 ms
//   BM_Algorithm5Step (verified)           <= 3 ms
// Fitness per beam is reported per distance mode. Run:
//   build/tests/bench/psoloc_bench --benchmark_filter='Pso|Algorithm|Fitness'

#include <benchmark/benchmark.h>

#include <memory>

#include "core/fitness/fitness.h"
#include "core/localize/make_localizer.h"
#include "core/localize/pose_search.h"
#include "core/scan/beam_selection.h"
#include "core/sim/lidar_simulator.h"
#include "core/sim/simulation.h"

namespace psoloc {
namespace {

Scan pepper_scan(const Pose2& pose) {
  return simulate_scan(RayWorld::from_walls(bundled_workspace()), pose, pepper_lidar_layout());
}

// Fitness (Eq. 3) per beam, per distance mode: items/s = beams scored per second.
void BM_FitnessPerBeam(benchmark::State& state) {
  const Map map = bundled_workspace();
  DistanceConfig config;
  config.mode = static_cast<DistanceMode>(state.range(0));
  auto distance = std::move(make_nearest_wall_distance(map, config)).value();
  auto space = make_search_space(map);
  ScanFitness fitness(*distance, space.get(), {});
  BeamSelection beams;
  beams.central_beams = 11;
  fitness.set_points(select_wall_points(pepper_scan(bundled_m_poses()[1]), beams));
  Rng rng(1);
  std::vector<Pose2> poses;
  for (int i = 0; i < 1024; ++i) {
    poses.emplace_back(rng.uniform(0.5, 3.5), rng.uniform(0.5, 2.7), rng.uniform(-kPi, kPi));
  }
  size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(fitness.evaluate(poses[k++ & 1023]));
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(fitness.point_count()));
  state.SetLabel(to_string(config.mode));
}
BENCHMARK(BM_FitnessPerBeam)
    ->Arg(static_cast<int>(DistanceMode::kDistanceField))
    ->Arg(static_cast<int>(DistanceMode::kExactSegments))
    ->Arg(static_cast<int>(DistanceMode::kEquidistantPoints));

// One optimizer run (Table 1: NP 70, Ni 100) on a 33-beam Pepper scan (FOV 44 deg).
void run_search(benchmark::State& state, OptimizerKind kind, const LocalizerConfig& base) {
  LocalizerConfig config = base;
  config.optimizer.kind = kind;
  config.beams.central_beams = 11;
  config.refinement.iterations = 0;
  config.alm.hypotheses = 1;
  config.distance.mode = DistanceMode::kDistanceField;
  const Map map = bundled_workspace();
  auto distance = std::move(make_nearest_wall_distance(map, config.distance)).value();
  auto space = make_search_space(map);
  auto optimizer = std::move(make_optimizer(config.optimizer)).value();
  PoseSearch search(*optimizer, *space, config);
  ScanFitness fitness(*distance, space.get(), config.fitness);
  fitness.set_points(select_wall_points(pepper_scan(bundled_m_poses()[1]), config.beams));
  uint64_t seed = 1;
  int64_t evaluations = 0;
  for (auto _ : state) {
    const PoseSearchResult result = search.search(fitness, std::nullopt, seed++);
    evaluations += result.evaluations;
    benchmark::DoNotOptimize(result.hypotheses.front().fitness);
  }
  state.counters["beams"] = static_cast<double>(fitness.point_count());
  state.counters["evals/run"] =
      static_cast<double>(evaluations) / static_cast<double>(state.iterations());
}
void BM_PsoRun(benchmark::State& state) { run_search(state, OptimizerKind::kPso, paper_preset()); }
void BM_GaRun(benchmark::State& state) { run_search(state, OptimizerKind::kGa, paper_preset()); }
void BM_GeoRun(benchmark::State& state) { run_search(state, OptimizerKind::kGeo, paper_preset()); }
BENCHMARK(BM_PsoRun)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_GaRun)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_GeoRun)->Unit(benchmark::kMicrosecond);

// Algorithm 4: the initial verified pair, from a fresh localizer each iteration.
void BM_Algorithm4Pair(benchmark::State& state) {
  const LocalizerConfig config = default_preset();
  const std::vector<Pose2> path = bundled_m_poses();
  const Scan first = pepper_scan(path[0]);
  const Scan second = pepper_scan(path[1]);
  const Pose2 delta = Pose2::between(path[0], path[1]);
  int localized = 0;
  for (auto _ : state) {
    state.PauseTiming();
    auto localizer = std::move(make_localizer(bundled_workspace(), config)).value();
    localizer->process(first, Pose2());
    state.ResumeTiming();
    localized += localizer->process(second, delta).status == LocalizationStatus::kLocalized;
  }
  state.counters["verified"] = static_cast<double>(localized) / state.iterations();
}
BENCHMARK(BM_Algorithm4Pair)->Unit(benchmark::kMicrosecond);

// Algorithm 5: one verified tracking step, default preset (global search).
void BM_Algorithm5Step(benchmark::State& state) {
  const LocalizerConfig config = default_preset();
  const std::vector<Pose2> path = bundled_m_poses();
  auto localizer = std::move(make_localizer(bundled_workspace(), config)).value();
  localizer->process(pepper_scan(path[0]), Pose2());
  localizer->process(pepper_scan(path[1]), Pose2::between(path[0], path[1]));
  // Alternate between M2 and M3 so every step is a real motion.
  const Scan scans[2] = {pepper_scan(path[2]), pepper_scan(path[1])};
  const Pose2 deltas[2] = {Pose2::between(path[1], path[2]), Pose2::between(path[2], path[1])};
  int k = 0;
  int localized = 0;
  for (auto _ : state) {
    localized += localizer->process(scans[k], deltas[k]).status == LocalizationStatus::kLocalized;
    k ^= 1;
  }
  state.counters["verified"] = static_cast<double>(localized) / state.iterations();
}
BENCHMARK(BM_Algorithm5Step)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace psoloc
