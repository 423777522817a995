#include "server/session/session_id.h"

#include <random>

#include <fmt/format.h>

namespace psoloc {

std::string make_session_id() {
  std::random_device device;
  std::string id;
  id.reserve(kSessionIdLength);
  for (int i = 0; i < 4; ++i) id += fmt::format("{:08x}", static_cast<uint32_t>(device()));
  return id;
}

Status validate_session_id(const std::string& id) {
  bool ok = id.size() == kSessionIdLength;
  for (char c : id) ok = ok && ((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'));
  if (ok) return Status::Ok();
  std::string shown;
  for (char c : id.substr(0, 40)) shown += (c >= 0x20 && c < 0x7f) ? c : '?';
  return make_error("session id '" + shown + "' is malformed: expected " +
                    std::to_string(kSessionIdLength) + " lowercase hex digits");
}

}  // namespace psoloc
