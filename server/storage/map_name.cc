#include "server/storage/map_name.h"

#include <fmt/format.h>

namespace psoloc {

namespace {

bool allowed(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '.' ||
         c == '_' || c == '-';
}

// The name as it may appear in a message: printable ASCII only, bounded length.
std::string printable(const std::string& name) {
  std::string out;
  for (char c : name.substr(0, 64)) {
    const auto u = static_cast<unsigned char>(c);
    out += (u >= 0x20 && u < 0x7f) ? c : '?';
  }
  if (name.size() > 64) out += "...";
  return out;
}

}  // namespace

Status validate_map_name(const std::string& name) {
  if (name.empty()) return make_error("map name is empty");
  if (name.size() > kMaxMapNameLength) {
    return make_error(
        fmt::format("map name is {} characters, must be 1..{}", name.size(), kMaxMapNameLength));
  }
  if (name == "." || name == "..") return make_error("map name '" + name + "' is reserved");
  for (size_t i = 0; i < name.size(); ++i) {
    if (!allowed(name[i])) {
      const auto u = static_cast<unsigned char>(name[i]);
      const std::string shown =
          (u >= 0x20 && u < 0x7f) ? fmt::format("'{}'", name[i]) : fmt::format("byte 0x{:02x}", u);
      return make_error(
          fmt::format("map name '{}' has {} at position {}; allowed are A-Z a-z 0-9 . _ -",
                      printable(name), shown, i));
    }
  }
  return Status::Ok();
}

}  // namespace psoloc
