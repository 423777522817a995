#pragma once

// Where the build and the sources are, for tests that read checked-in files
// (README.md, docs/config.md) or run built programs.

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace psoloc::testing {

// The build directory: $PSOLOC_BINARY_DIR, else the parent of the folder holding
// this test executable (<build>/tests/), as ctest does not always pass the variable.
inline std::filesystem::path build_dir() {
  if (const char* dir = std::getenv("PSOLOC_BINARY_DIR"); dir != nullptr && *dir != '\0') {
    return dir;
  }
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return exe.parent_path().parent_path();
}

// The repository root, from this header's path (tests/support/source_dir.h). Ninja
// (and ccache's base_dir) compile by paths relative to the build directory, so a
// relative one is taken from there.
inline std::filesystem::path source_dir() {
  std::filesystem::path file(__FILE__);
  if (file.is_relative()) file = build_dir() / file;
  return file.lexically_normal().parent_path().parent_path().parent_path();
}

}  // namespace psoloc::testing
