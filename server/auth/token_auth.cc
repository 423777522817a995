#include "server/auth/token_auth.h"

#include <fstream>

namespace psoloc {

bool constant_time_equal(const std::string& a, const std::string& b) {
  // Walk the longer input fully so the time does not depend on where they differ.
  const size_t n = std::max(a.size(), b.size());
  unsigned char diff = a.size() == b.size() ? 0 : 1;
  for (size_t i = 0; i < n; ++i) {
    const auto x = static_cast<unsigned char>(i < a.size() ? a[i] : 0);
    const auto y = static_cast<unsigned char>(i < b.size() ? b[i] : 0);
    diff = static_cast<unsigned char>(diff | (x ^ y));
  }
  return diff == 0;
}

grpc::Status TokenAuth::check(const grpc::ServerContextBase& context) const {
  if (token_.empty()) return grpc::Status::OK;
  const auto& metadata = context.client_metadata();
  auto it = metadata.find("authorization");
  if (it == metadata.end()) {
    return {grpc::StatusCode::UNAUTHENTICATED, "missing 'authorization: Bearer <token>' metadata"};
  }
  const std::string value(it->second.data(), it->second.size());
  static constexpr const char kPrefix[] = "Bearer ";
  const std::string presented =
      value.rfind(kPrefix, 0) == 0 ? value.substr(sizeof(kPrefix) - 1) : std::string();
  if (!constant_time_equal(presented, token_)) {
    return {grpc::StatusCode::UNAUTHENTICATED, "invalid bearer token"};
  }
  return grpc::Status::OK;
}

Result<std::string> load_token_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) return make_error("cannot read token file " + path.string());
  std::string line;
  std::getline(in, line);
  const auto first = line.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return make_error("token file " + path.string() + " is empty");
  const auto last = line.find_last_not_of(" \t\r\n");
  return line.substr(first, last - first + 1);
}

}  // namespace psoloc
