#pragma once

// One shape for every parameter-range error in the core:
// "<field> is <value>, must be <rule>", e.g. "mcl.z_hit is -1.000000, must be >= 0".

#include <string>

#include "core/common/result.h"

namespace psoloc {

inline Status require_rule(bool ok, const std::string& field, double value,
                           const std::string& rule) {
  if (ok) return Status::Ok();
  return make_error(field + " is " + std::to_string(value) + ", must be " + rule);
}

}  // namespace psoloc
