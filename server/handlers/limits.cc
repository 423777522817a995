#include "server/handlers/limits.h"

#include <fmt/format.h>

#include <utility>

#include "wire/map_convert.h"
#include "wire/scan_convert.h"

namespace psoloc {

namespace {

grpc::Status exhausted(const std::string& message) {
  return {grpc::StatusCode::RESOURCE_EXHAUSTED, message};
}

}  // namespace

grpc::Status check_map_limits(const v1::Map& map, const ServerLimits& limits) {
  const MapSize size = map_size(map);
  if (size.cells > limits.max_map_cells) {
    return exhausted(fmt::format("{} has {} cells, the server allows {}",
                                 map.has_walls() ? "map.walls.free_space" : "map.grid", size.cells,
                                 limits.max_map_cells));
  }
  if (size.segments > limits.max_map_segments) {
    return exhausted(fmt::format("map.walls has {} walls, the server allows {}", size.segments,
                                 limits.max_map_segments));
  }
  return grpc::Status::OK;
}

grpc::Status check_scan_limits(const v1::Scan& scan, const ServerLimits& limits,
                               const std::string& path) {
  const size_t beams = beam_count(scan);
  if (beams > limits.max_beams_per_scan) {
    return exhausted(fmt::format("{} has {} beams, the server allows {}", path, beams,
                                 limits.max_beams_per_scan));
  }
  return grpc::Status::OK;
}

grpc::Status check_config_limits(const LocalizerConfig& config, const ServerLimits& limits) {
  const OptimizerConfig& o = config.optimizer;
  const GlobalSearchConfig& g = config.global;
  const std::pair<const char*, int64_t> populations[] = {
      {"optimizer.pso.population", o.pso.population},
      {"optimizer.ga.population", o.ga.population},
      {"optimizer.geo.population", o.geo.population},
      // The global search's swarm, when it runs.
      {"global.seeds * global.copies_per_seed",
       g.enabled ? int64_t{g.seeds} * int64_t{g.copies_per_seed} : 0},
  };
  for (const auto& [key, population] : populations) {
    if (population > static_cast<int64_t>(limits.max_population)) {
      return exhausted(fmt::format("config: {} is {}, the server allows {}", key, population,
                                   limits.max_population));
    }
  }
  if (static_cast<int64_t>(o.stopping.max_iterations) >
      static_cast<int64_t>(limits.max_iterations)) {
    return exhausted(fmt::format("config: optimizer.iterations is {}, the server allows {}",
                                 o.stopping.max_iterations, limits.max_iterations));
  }
  return grpc::Status::OK;
}

}  // namespace psoloc
