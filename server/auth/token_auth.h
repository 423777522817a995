#pragma once

// Optional bearer-token authentication: with a token configured, every call must
// carry the metadata "authorization: Bearer <token>", else UNAUTHENTICATED. The
// comparison takes constant time, and the token is never logged.

#include <filesystem>
#include <string>

#include <grpcpp/server_context.h>

#include "core/common/result.h"

namespace psoloc {

class TokenAuth {
 public:
  TokenAuth() = default;  // no token: every call is allowed
  explicit TokenAuth(std::string token) : token_(std::move(token)) {}

  bool enabled() const { return !token_.empty(); }
  grpc::Status check(const grpc::ServerContextBase& context) const;

 private:
  std::string token_;
};

// True when a == b, in time depending only on the lengths.
bool constant_time_equal(const std::string& a, const std::string& b);

// Reads a token file: the first line, surrounding whitespace trimmed; an error when
// it is unreadable or empty.
Result<std::string> load_token_file(const std::filesystem::path& path);

}  // namespace psoloc
