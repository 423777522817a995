#pragma once

// The one validator of a LocalizerConfig: every schema row's type and range
// (config_schema.h) and the few rules that tie fields together. Messages name the
// key as in YAML, in its display unit: "optimizer.pso.population is 1, must be in
// [2, 100000]", "alm.max_rotation_error_deg is 0, must be > 0".

#include "core/common/result.h"
#include "core/localize/localizer_config.h"

namespace psoloc {

Status validate(const LocalizerConfig& config);

}  // namespace psoloc
