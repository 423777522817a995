// CARMEN parsing and simulator ray casting. Run:
//   psoloc_bench --benchmark_filter='CarmenLog|SimulateScan'

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "core/io/carmen_log.h"
#include "core/io/carmen_writer.h"
#include "core/io/compressed_input.h"
#include "core/sim/bundled_workspace.h"
#include "core/sim/lidar_simulator.h"
#include "core/sim/simulation.h"

namespace {

std::filesystem::path intel_path() {
  const char* env = std::getenv("PSOLOC_SHARED_DIR");
  const std::filesystem::path shared = env != nullptr ? env : "../shared";
  return shared / "data/kuemmerle_slam_benchmark/intel.clf.xz";
}

// Parsing only (text already decompressed in memory): Intel's 40 552 lines.
void BM_CarmenLogParseIntel(benchmark::State& state) {
  const psoloc::Result<std::string> text = psoloc::read_whole_file(intel_path());
  if (!text.ok()) {
    state.SkipWithError(("Intel log not found: " + text.error()).c_str());
    return;
  }
  for (auto _ : state) {
    psoloc::Result<psoloc::CarmenLog> log = psoloc::parse_carmen_log(*text, "intel.clf");
    benchmark::DoNotOptimize(log.ok());
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) *
                          static_cast<int64_t>(text->size()));
}
BENCHMARK(BM_CarmenLogParseIntel)->Unit(benchmark::kMillisecond);

// Decompression plus parsing, as `psoloc localize --log intel.clf.xz` does.
void BM_CarmenLogReadIntelXz(benchmark::State& state) {
  if (!std::filesystem::exists(intel_path())) {
    state.SkipWithError("Intel log not found");
    return;
  }
  for (auto _ : state) {
    psoloc::Result<psoloc::CarmenLog> log = psoloc::read_carmen_log(intel_path());
    benchmark::DoNotOptimize(log.ok());
  }
}
BENCHMARK(BM_CarmenLogReadIntelXz)->Unit(benchmark::kMillisecond);

// One Pepper scan (45 beams) in the bundled workspace.
void BM_SimulateScanPepper(benchmark::State& state) {
  const psoloc::RayWorld world = psoloc::RayWorld::from_walls(psoloc::bundled_workspace());
  const psoloc::LidarLayout layout = psoloc::pepper_lidar_layout();
  const psoloc::Pose2 pose = psoloc::bundled_m_poses()[4];
  for (auto _ : state) benchmark::DoNotOptimize(psoloc::simulate_scan(world, pose, layout));
}
BENCHMARK(BM_SimulateScanPepper);

}  // namespace
