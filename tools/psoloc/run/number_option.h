#pragma once

// Whole-number flags (--seed, --max-scans, ...) checked by the one number reader,
// parse_unsigned (core/common/parse_number.h). CLI11's own conversion wraps
// "--seed -3" to 18446744073709551613; this validator runs on the text first, so
// negative, overflowing and non-numeric values are refused naming the flag.

#include <CLI/CLI.hpp>

#include <cstdint>
#include <limits>
#include <type_traits>

namespace psoloc {

// A validator for an unsigned flag of type T: 0..max of T.
CLI::Validator whole_number(uint64_t max);

template <typename T>
CLI::Validator whole_number_of() {
  static_assert(std::is_unsigned_v<T>, "whole_number_of is for unsigned flags");
  return whole_number(std::numeric_limits<T>::max());
}

}  // namespace psoloc
