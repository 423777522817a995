#pragma once

// make_localizer: the one way to get a Localizer for a map and a config. It picks
// ALM-wrapped PSO / GA / GEO, the plain optimizer (ALM off), or dead reckoning.

#include <memory>

#include "core/common/result.h"
#include "core/localize/localizer.h"
#include "core/localize/localizer_config.h"
#include "core/localize/prepared_map.h"
#include "core/map/map.h"

namespace psoloc {

// Validates the config, then builds the optimizer and the localizer's own state on
// the shared prepared map, which must be prepared with config.distance
// (same_distance_structure). No map copy, no distance field: cheap per session.
Result<std::unique_ptr<Localizer>> make_localizer(std::shared_ptr<const PreparedMap> prepared,
                                                  const LocalizerConfig& config);

// One localizer with a map of its own: prepares the map (prepare_map) for it alone.
Result<std::unique_ptr<Localizer>> make_localizer(const Map& map, const LocalizerConfig& config);

}  // namespace psoloc
