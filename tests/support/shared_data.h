#pragma once

// Locates ../shared (the paper's public datasets). Tests that need a dataset call
// PSOLOC_REQUIRE_SHARED_FILE, which skips with a clear message when it is absent.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace psoloc::testing {

inline std::filesystem::path shared_dir() {
  if (const char* env = std::getenv("PSOLOC_SHARED_DIR"); env != nullptr && *env != '\0') {
    return env;
  }
  return std::filesystem::path("..") / "shared";
}

inline std::filesystem::path shared_file(const std::string& relative) {
  return shared_dir() / relative;
}

}  // namespace psoloc::testing

#define PSOLOC_REQUIRE_SHARED_FILE(relative)                                           \
  do {                                                                                 \
    if (!std::filesystem::exists(::psoloc::testing::shared_file(relative))) {          \
      GTEST_SKIP() << "dataset " << ::psoloc::testing::shared_file(relative)           \
                   << " is not present (set PSOLOC_SHARED_DIR to the shared/ folder)"; \
    }                                                                                  \
  } while (0)
