#pragma once

// Core maps <-> the SDK's plain map types (psoloc/client/maps.h), for tools that
// hold a core Map (benchmarks, `psoloc map get --out`). Robot programs upload map
// files instead (Client::put_map_file), parsed by the server.

#include <string>

#include "core/common/result.h"
#include "core/map/map.h"
#include "psoloc/client/maps.h"

namespace psoloc {

client::Map to_client(const Map& map, const std::string& name);
// Validated as the core validates a map (an error names what is wrong).
Result<Map> from_client(const client::Map& map);

}  // namespace psoloc
