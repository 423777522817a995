#pragma once

// SessionConfig <-> core LocalizerConfig. from_proto starts from the preset
// ("paper" -> paper_preset(), "building" -> building_preset(), "default" or "" ->
// default_preset()); then every
// non-zero plain field, and every present `optional` field, overrides it. The
// result is checked with the core's validate(LocalizerConfig).
//
// tools/psoloc reuses this to send a YAML config to a server:
//   LocalizerConfig c = load_localizer_config(...); v1::SessionConfig p = to_proto(c);

#include "core/common/result.h"
#include "core/localize/localizer_config.h"
#include "psoloc/v1/session_service.pb.h"

namespace psoloc {

// Every field set explicitly (preset left empty), so from_proto(to_proto(c))
// reproduces c. Not carried: record_swarm (a server never records swarms).
// population is that of the selected optimizer; pso_/ga_/geo_population carry all three.
v1::SessionConfig to_proto(const LocalizerConfig& config);

// Errors name the field: "config.pso_inertia is NaN", "config.preset is 'fast',
// expected 'default', 'paper' or 'building'", "config: optimizer.pso.population is 1,
// must be >= 2", "config.global.max_velocity is NaN", "config: global.seeds is 0, ...".
Result<LocalizerConfig> from_proto(const v1::SessionConfig& config);

v1::OptimizerKind to_proto(OptimizerKind kind);
v1::DistanceMode to_proto(DistanceMode mode);
v1::AlmCheck to_proto(AlmCheck check);
v1::GlobalTracker to_proto(GlobalTracker tracker);

}  // namespace psoloc
