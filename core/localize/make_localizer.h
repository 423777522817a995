#pragma once

// make_localizer: the one way to get a Localizer for a map and a config. It picks
// ALM-wrapped PSO / GA / GEO, the plain optimizer (ALM off), or dead reckoning.

#include <memory>

#include "core/common/result.h"
#include "core/localize/localizer.h"
#include "core/localize/localizer_config.h"
#include "core/map/map.h"

namespace psoloc {

// Validates the config and the map, then builds the distance structure, search
// space and optimizer. The map is copied into the localizer.
Result<std::unique_ptr<Localizer>> make_localizer(const Map& map, const LocalizerConfig& config);

}  // namespace psoloc
