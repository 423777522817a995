#pragma once

// CommandError: how a subcommand reports a one-line cause; main prints it and
// exits non-zero. Thrown only inside the tool, never across a library API.

#include <stdexcept>
#include <string>

namespace psoloc {

class CommandError : public std::runtime_error {
 public:
  explicit CommandError(const std::string& message, int exit_code = 1)
      : std::runtime_error(message), exit_code_(exit_code) {}
  int exit_code() const { return exit_code_; }

 private:
  int exit_code_;
};

}  // namespace psoloc
