#include "core/common/parse_number.h"

namespace psoloc {

Result<uint64_t> parse_unsigned(std::string_view text, const std::string& what, uint64_t max) {
  const auto refuse = [&] {
    return make_error(what + " is '" + std::string(text) + "', expected a whole number in 0-" +
                      std::to_string(max));
  };
  if (text.empty()) return refuse();
  uint64_t value = 0;
  for (const char c : text) {
    if (c < '0' || c > '9') return refuse();
    const auto digit = static_cast<uint64_t>(c - '0');
    if (value > (max - digit) / 10) return refuse();  // value * 10 + digit > max
    value = value * 10 + digit;
  }
  return value;
}

}  // namespace psoloc
