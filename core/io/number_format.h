#pragma once

// Shortest text that reads back as the same double ("0.0505", not
// "0.050500000000000003"), with a ".0" on whole numbers so YAML keeps them floats.

#include <charconv>
#include <string>

namespace psoloc {

inline std::string format_double(double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  std::string text(buffer, result.ptr);
  if (text.find_first_of(".eEn") == std::string::npos) text += ".0";  // n: nan / inf
  return text;
}

}  // namespace psoloc
