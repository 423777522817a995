// Localization benchmarks on the bundled workspace with Pepper's three lasers.
// Targets (issue 2), median on one core of the project machine:
//   BM_PsoRun/33 beams (NP 70, Ni 100)     <= 1 ms
//   BM_Algorithm5Step (verified)           <= 3 ms
// Fitness per beam is reported per distance mode. The distance-field benchmarks run
// once per fitness kernel (portable, avx2; fitness_kernel.h), side by side; a kernel
// this CPU lacks is skipped with an error. Run:
//   build/tests/bench/psoloc_bench --benchmark_filter='Pso|Algorithm|Fitness'

#include <benchmark/benchmark.h>

#include <memory>

#include "core/distance/distance_field.h"
#include "core/distance/fitness_kernel.h"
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

// Forces `kernel` on a distance field (other modes have no kernels). False, with the
// benchmark skipped, if this CPU cannot run it.
bool use_kernel(NearestWallDistance& distance, FitnessKernel kernel, benchmark::State& state) {
  auto* field = dynamic_cast<DistanceField*>(&distance);
  if (field == nullptr) return true;
  if (Status status = field->set_fitness_kernel(kernel); !status.ok()) {
    state.SkipWithError(status.error().c_str());
    return false;
  }
  return true;
}

// Fitness (Eq. 3) per beam, per distance mode: items/s = beams scored per second.
void BM_FitnessPerBeam(benchmark::State& state, DistanceMode mode, FitnessKernel kernel) {
  const Map map = bundled_workspace();
  DistanceConfig config;
  config.mode = mode;
  auto distance = std::move(make_nearest_wall_distance(map, config)).value();
  if (!use_kernel(*distance, kernel, state)) return;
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
  state.SetLabel(mode == DistanceMode::kDistanceField ? to_string(mode) + ", " + to_string(kernel)
                                                      : to_string(mode));
}
BENCHMARK_CAPTURE(BM_FitnessPerBeam, distance_field_portable, DistanceMode::kDistanceField,
                  FitnessKernel::kPortable);
BENCHMARK_CAPTURE(BM_FitnessPerBeam, distance_field_avx2, DistanceMode::kDistanceField,
                  FitnessKernel::kAvx2);
BENCHMARK_CAPTURE(BM_FitnessPerBeam, exact_segments, DistanceMode::kExactSegments,
                  FitnessKernel::kPortable);
BENCHMARK_CAPTURE(BM_FitnessPerBeam, equidistant_points, DistanceMode::kEquidistantPoints,
                  FitnessKernel::kPortable);

// One optimizer run (Table 1: NP 70, Ni 100) on a 33-beam Pepper scan (FOV 44 deg).
void run_search(benchmark::State& state, OptimizerKind kind, FitnessKernel kernel) {
  LocalizerConfig config = paper_preset();
  config.optimizer.kind = kind;
  config.beams.central_beams = 11;
  config.refinement.iterations = 0;
  config.alm.hypotheses = 1;
  config.distance.mode = DistanceMode::kDistanceField;
  const Map map = bundled_workspace();
  auto distance = std::move(make_nearest_wall_distance(map, config.distance)).value();
  if (!use_kernel(*distance, kernel, state)) return;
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
  state.SetLabel(to_string(kernel));
}
void BM_PsoRun(benchmark::State& state, FitnessKernel kernel) {
  run_search(state, OptimizerKind::kPso, kernel);
}
void BM_GaRun(benchmark::State& state, FitnessKernel kernel) {
  run_search(state, OptimizerKind::kGa, kernel);
}
void BM_GeoRun(benchmark::State& state, FitnessKernel kernel) {
  run_search(state, OptimizerKind::kGeo, kernel);
}
BENCHMARK_CAPTURE(BM_PsoRun, portable, FitnessKernel::kPortable)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_PsoRun, avx2, FitnessKernel::kAvx2)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_GaRun, portable, FitnessKernel::kPortable)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_GaRun, avx2, FitnessKernel::kAvx2)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_GeoRun, portable, FitnessKernel::kPortable)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_GeoRun, avx2, FitnessKernel::kAvx2)->Unit(benchmark::kMicrosecond);

// Algorithm 4: the initial verified pair, from a fresh localizer each iteration.
void BM_Algorithm4Pair(benchmark::State& state) {
  const LocalizerConfig config = room_preset();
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

// Algorithm 5: one verified tracking step after an Algorithm 4 pair.
void BM_Algorithm5Step(benchmark::State& state) {
  const LocalizerConfig config = room_preset();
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
