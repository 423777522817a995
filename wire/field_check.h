#pragma once

// Small helpers for from_proto validation: each failure names the field path, e.g.
// "scan.lasers[1].ranges[7] is NaN". Shared by every *_convert.cc.

#include <cmath>
#include <string>
#include <string_view>

#include <fmt/format.h>

#include "core/common/result.h"

namespace psoloc::convert {

// Shortest round-trip text of a number: -0.05, not -0.050000.
inline std::string format_number(double value) {
  if (std::isnan(value)) return "NaN";
  return fmt::format("{}", value);
}

inline std::string field(std::string_view parent, std::string_view name) {
  return fmt::format("{}.{}", parent, name);
}

inline std::string indexed(std::string_view parent, size_t index) {
  return fmt::format("{}[{}]", parent, index);
}

// NaN and +-inf are errors.
inline Status check_finite(double value, const std::string& path) {
  if (std::isnan(value)) return make_error(path + " is NaN");
  if (!std::isfinite(value))
    return make_error(path + " is " + format_number(value) + ", must be finite");
  return Status::Ok();
}

inline Status check_positive(double value, const std::string& path) {
  if (Status s = check_finite(value, path); !s.ok()) return s;
  if (value <= 0.0) return make_error(path + " is " + format_number(value) + ", must be > 0");
  return Status::Ok();
}

inline Status check_non_negative(double value, const std::string& path) {
  if (Status s = check_finite(value, path); !s.ok()) return s;
  if (value < 0.0) return make_error(path + " is " + format_number(value) + ", must be >= 0");
  return Status::Ok();
}

}  // namespace psoloc::convert

// Returns the error of a Status expression from a function returning Status or Result<T>.
#define PSOLOC_RETURN_IF_ERROR(expr)                                      \
  do {                                                                    \
    if (::psoloc::Status psoloc_status_ = (expr); !psoloc_status_.ok()) { \
      return ::psoloc::make_error(psoloc_status_.error());                \
    }                                                                     \
  } while (0)
