#pragma once

// HOST:PORT as a user types it for psoloc-server --listen and --http and the CLI's
// --server: the one parser, so every address is validated the same way. A port is
// 0-65535 (0: the server picks a free one); IPv6 hosts are written in brackets
// ("[::1]:50051").

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "core/common/result.h"

namespace psoloc {

// psoloc-server's gRPC port when an address gives none (the README's examples,
// `--server localhost`).
inline constexpr uint16_t kDefaultServerPort = 50051;

struct HostPort {
  std::string host;  // without brackets: "127.0.0.1", "::1", "robot-lab.local"
  uint16_t port = 0;
  // "host:port", bracketing an IPv6 host.
  std::string to_string() const;
};

// Parses `text`; without a port it takes `default_port`, or is an error when that
// is nullopt. `flag` names the option in errors: "--listen: port 99999 of
// '127.0.0.1:99999' is out of range 0-65535".
Result<HostPort> parse_host_port(std::string_view text, const std::string& flag,
                                 std::optional<uint16_t> default_port = std::nullopt);

// `listen` (a parsed-valid address) with its port replaced by the bound one:
// "[::1]:0" -> "[::1]:41234".
std::string with_port(std::string_view listen, uint16_t port);

}  // namespace psoloc
