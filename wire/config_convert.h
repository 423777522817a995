#pragma once

// SessionConfig <-> core LocalizerConfig, a loop over the config schema rows
// (core/config/config_schema.h): the wire carries a preset, the typed optimizer,
// seed and initial pose, and keyed overrides with the YAML's dotted keys and units.
//
// tools reuse this to send a YAML config to a server:
//   LocalizerConfig c = load_localizer_config(...); v1::SessionConfig p = to_proto(c);

#include "core/common/result.h"
#include "core/localize/localizer_config.h"
#include "psoloc/v1/session_service.pb.h"

namespace psoloc {

// The closest preset plus an override for every row that differs from it, so
// from_proto(to_proto(c)) reproduces c exactly. Not carried: record_swarm (a
// server never records swarms).
v1::SessionConfig to_proto(const LocalizerConfig& config);

// The wire's yaml (a config file's text) is read over the preset by the YAML reader
// of `psoloc localize --config`, before the typed fields and overrides.
// Errors name the field or key: "config.preset: unknown preset 'fast' (...)",
// "config.overrides[2]: unknown key 'optimizer.pso.populaton'; did you mean ...",
// "config: optimizer.pso.population is 1, must be in [2, 100000]".
Result<LocalizerConfig> from_proto(const v1::SessionConfig& config);

}  // namespace psoloc
