#include "core/mapping/wall_map_from_scans.h"

#include <utility>

namespace psoloc {

Result<WallMapBuild> build_wall_map_from_scans(const std::vector<PosedScan>& scans,
                                               const LineExtractionConfig& lines,
                                               const OccupancyMappingConfig& grid_config) {
  Result<WallMap> map = extract_wall_map(scans, lines);
  if (!map.ok()) return make_error(map.error());
  Result<OccupancyGrid> grid = build_occupancy_grid(scans, grid_config);
  if (!grid.ok()) return make_error(grid.error());
  WallMapBuild build;
  build.map = std::move(map).value();
  build.map.free_space = free_space_of(*grid);
  if (Status s = validate(build.map); !s.ok()) return make_error("walls: " + s.error());
  build.grid = std::move(grid).value();
  build.fitness = measure_wall_map_fitness(build.map, build.grid, scans, lines);
  return build;
}

}  // namespace psoloc
