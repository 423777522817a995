#pragma once

// parse_unsigned: the one reader of whole non-negative integers typed by a user
// (--seed, ports, --max-scans, ...). strtoull alone accepts "-3" (it wraps to
// 18446744073709551613), leading blanks, "+5" and "12abc"; this accepts only
// decimal digits and refuses values above `max` instead of wrapping.

#include <cstdint>
#include <limits>
#include <string>
#include <string_view>

#include "core/common/result.h"

namespace psoloc {

// `what` names the value in the error, e.g. "--seed is '-3', expected a whole number in
// 0-18446744073709551615".
Result<uint64_t> parse_unsigned(std::string_view text, const std::string& what,
                                uint64_t max = std::numeric_limits<uint64_t>::max());

}  // namespace psoloc
