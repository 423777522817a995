#pragma once

// PreparedMap: everything a localizer reads from a map and never writes, built once:
// the core map, its nearest-wall distance (for a grid or a wall map in the default
// mode, the distance field: most of a session's memory) and its search space (the
// free-space region and its mask). It is immutable and shared (shared_ptr<const>)
// by every localizer built on it, so N sessions on one map cost one field, not N.
// The localizers only read it, concurrently (const methods, no mutable state).

#include <memory>

#include "core/common/result.h"
#include "core/distance/nearest_wall_distance.h"
#include "core/map/map.h"
#include "core/map/search_space.h"

namespace psoloc {

struct PreparedMap {
  Map map;
  DistanceConfig distance_config;  // what `distance` was built with
  std::shared_ptr<const NearestWallDistance> distance;
  std::shared_ptr<const SearchSpace> space;
};

// Validates the map, then builds the distance structure and the search space.
// Fails with a message naming the map or the distance setting.
Result<std::shared_ptr<const PreparedMap>> prepare_map(Map map, const DistanceConfig& config);

// True when a distance structure built with `a` is the one `b` asks for: the same
// mode and the same values of that mode's parameters (the others are not used).
bool same_distance_structure(const DistanceConfig& a, const DistanceConfig& b);

}  // namespace psoloc
