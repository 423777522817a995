// Nearest-wall distance per point for each DistanceMode on a 4 x 3.2 m room (the
// bundled-style map), and building a distance field for a 2000 x 2000 grid.
// Run: psoloc_bench --benchmark_filter=Distance

#include <benchmark/benchmark.h>

#include <vector>

#include "core/common/random.h"
#include "core/distance/distance_field.h"
#include "core/distance/nearest_wall_distance.h"

namespace psoloc {
namespace {

// The room: outer walls, a 0.4 m pillar and a free-standing wall.
WallMap room() {
  WallMap map;
  map.polygons.push_back({{0.0, 0.0}, {4.0, 0.0}, {4.0, 3.2}, {0.0, 3.2}});
  map.polygons.push_back({{2.6, 1.8}, {3.0, 1.8}, {3.0, 2.2}, {2.6, 2.2}});
  map.segments.push_back({{1.0, 1.0}, {1.5, 1.0}});
  return map;
}

// Query points as a scan transformed by candidate poses would give: inside the room
// and a little outside.
std::vector<Eigen::Vector2f> room_queries(size_t count) {
  Rng rng(42);
  std::vector<Eigen::Vector2f> points;
  for (size_t i = 0; i < count; ++i) {
    points.emplace_back(static_cast<float>(rng.uniform(-0.3, 4.3)),
                        static_cast<float>(rng.uniform(-0.3, 3.5)));
  }
  return points;
}

void BM_Distance(benchmark::State& state, DistanceMode mode) {
  DistanceConfig config;
  config.mode = mode;  // defaults: 0.01 m points, 0.02 m field, 1 m margin
  auto distance = make_nearest_wall_distance(Map(room()), config);
  if (!distance.ok()) {
    state.SkipWithError(distance.error().c_str());
    return;
  }
  const std::vector<Eigen::Vector2f> points = room_queries(4096);
  std::vector<float> out(points.size());
  for (auto _ : state) {
    (*distance)->distances(points, out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * points.size()));
  state.counters["ns_per_point"] =
      benchmark::Counter(static_cast<double>(state.iterations() * points.size()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK_CAPTURE(BM_Distance, distance_field, DistanceMode::kDistanceField);
BENCHMARK_CAPTURE(BM_Distance, exact_segments, DistanceMode::kExactSegments);
BENCHMARK_CAPTURE(BM_Distance, equidistant_points, DistanceMode::kEquidistantPoints);

// The same lookups through one virtual distance() call per point, for comparison
// with the batch path above.
void BM_DistanceFieldSinglePointCalls(benchmark::State& state) {
  auto distance = make_nearest_wall_distance(Map(room()), DistanceConfig{});
  const NearestWallDistance& d = **distance;
  const std::vector<Eigen::Vector2f> points = room_queries(4096);
  for (auto _ : state) {
    double sum = 0.0;
    for (const Eigen::Vector2f& p : points) sum += d.distance(p.cast<double>());
    benchmark::DoNotOptimize(sum);
  }
  state.counters["ns_per_point"] =
      benchmark::Counter(static_cast<double>(state.iterations() * points.size()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_DistanceFieldSinglePointCalls);

void BM_DistanceFieldBuildRoom(benchmark::State& state) {
  const Map map(room());
  for (auto _ : state) {
    auto field = DistanceField::build(map, DistanceConfig{});
    benchmark::DoNotOptimize(field.ok());
  }
}
BENCHMARK(BM_DistanceFieldBuildRoom)->Unit(benchmark::kMillisecond);

// 2000 x 2000 cells at 0.05 m (100 x 100 m): random rooms' outlines and random walls.
OccupancyGrid big_grid() {
  OccupancyGrid grid;
  grid.width = 2000;
  grid.height = 2000;
  grid.resolution_m = 0.05;
  grid.cells.assign(static_cast<size_t>(grid.width) * grid.height, OccupancyGrid::kFree);
  Rng rng(7);
  const auto set = [&](int col, int row) {
    if (col >= 0 && col < grid.width && row >= 0 && row < grid.height) {
      grid.cells[static_cast<size_t>(row) * grid.width + col] = OccupancyGrid::kOccupied;
    }
  };
  for (int room = 0; room < 300; ++room) {
    const int c0 = static_cast<int>(rng.uniform_index(1900));
    const int r0 = static_cast<int>(rng.uniform_index(1900));
    const int w = 20 + static_cast<int>(rng.uniform_index(180));
    const int h = 20 + static_cast<int>(rng.uniform_index(180));
    for (int c = c0; c <= c0 + w; ++c) {
      set(c, r0);
      set(c, r0 + h);
    }
    for (int r = r0; r <= r0 + h; ++r) {
      set(c0, r);
      set(c0 + w, r);
    }
  }
  for (int wall = 0; wall < 300; ++wall) {
    double x = rng.uniform(0.0, 2000.0);
    double y = rng.uniform(0.0, 2000.0);
    const double angle = rng.uniform(0.0, 2.0 * kPi);
    for (int step = 0; step < 150; ++step) {
      set(static_cast<int>(x), static_cast<int>(y));
      x += std::cos(angle);
      y += std::sin(angle);
    }
  }
  return grid;
}

void BM_DistanceFieldBuildGrid2000(benchmark::State& state) {
  const Map map(big_grid());
  DistanceConfig config;
  config.field_resolution_m = static_cast<double>(state.range(0)) / 1000.0;
  for (auto _ : state) {
    auto field = DistanceField::build(map, config);
    if (!field.ok()) {
      state.SkipWithError(field.error().c_str());
      break;
    }
    state.counters["nodes"] = static_cast<double>(field->width()) * field->height();
    benchmark::DoNotOptimize(field->node_value(0, 0));
  }
}
// Field at the grid's 0.05 m, and at the 0.02 m default.
BENCHMARK(BM_DistanceFieldBuildGrid2000)->Arg(50)->Arg(20)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace psoloc
