#pragma once

// FUZZ_CHECK: an invariant the fuzzed code promises. A violation prints the
// message and aborts, which libFuzzer reports as a crash with the input saved.

#include <cstdio>
#include <cstdlib>
#include <string>

namespace psoloc::fuzz {

[[noreturn]] inline void check_failed(const char* file, int line, const char* condition,
                                      const std::string& message) {
  std::fprintf(stderr, "%s:%d: FUZZ_CHECK(%s) failed: %s\n", file, line, condition,
               message.c_str());
  std::abort();
}

}  // namespace psoloc::fuzz

#define FUZZ_CHECK(condition, message)                                                       \
  do {                                                                                       \
    if (!(condition)) ::psoloc::fuzz::check_failed(__FILE__, __LINE__, #condition, message); \
  } while (false)
