#pragma once

// The machine and its load average, for the top of a benchmark report: the machines
// are shared, so every figure says how busy the machine was when it was measured.

#include <string>

namespace psoloc {

// "x86_64, 2 hardware threads, load average <when>0.52 / 0.61 / 0.70 (1/5/15 min;
// shared machine)"; `when` is e.g. "at the end " or empty.
std::string machine_load_line(const std::string& when);

}  // namespace psoloc
