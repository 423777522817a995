#pragma once

// The whole `map build --walls` pipeline on scans with known poses: the wall map of
// line_extraction.h, its free space from the same scans' free rays (the occupancy
// grid's free cells, so the localizer's search space is the grid's), and the check
// that the result explains the scans (wall_map_fitness.h).

#include <vector>

#include "core/common/result.h"
#include "core/map/occupancy_grid.h"
#include "core/map/wall_map.h"
#include "core/mapping/line_extraction.h"
#include "core/mapping/occupancy_mapping.h"
#include "core/mapping/wall_map_fitness.h"

namespace psoloc {

struct WallMapBuild {
  WallMap map;         // walls + free_space
  OccupancyGrid grid;  // built from the same scans: the free space and the yardstick
  WallMapFitness fitness;
};

// Fails on a bad config or when no wall (or no free cell) is found; an unfit map is
// returned, with fitness.fit false and the reason.
Result<WallMapBuild> build_wall_map_from_scans(const std::vector<PosedScan>& scans,
                                               const LineExtractionConfig& lines,
                                               const OccupancyMappingConfig& grid);

}  // namespace psoloc
