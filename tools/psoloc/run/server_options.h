#pragma once

// The connection flags shared by the networked commands (map, session, localize --server):
// --server, --token-file, --tls-ca, --timeout.

#include <CLI/CLI.hpp>

#include <memory>
#include <string>

#include "core/common/host_port.h"
#include "psoloc/client/client.h"

namespace psoloc {

// Named apart from server/server_options.h's ServerOptions (psoloc-server's flags):
// the bench commands link both, and two classes of one name break the ODR.
struct ConnectionOptions {
  std::string address = "127.0.0.1:" + std::to_string(kDefaultServerPort);
  std::string token_file;   // bearer token, first line of the file
  std::string tls_ca;       // PEM root certificates; set = TLS
  double timeout_s = 30.0;  // per unary call
};

// Registers the flags on a subcommand; `options` must outlive parsing.
void add_server_options(CLI::App& command, ConnectionOptions& options);

// Throws CommandError with a one-line cause (unreadable token or CA file, bad flag).
std::unique_ptr<client::Client> connect_client(const ConnectionOptions& options);

// "NOT_FOUND: map 'x' ..." -> a CommandError naming what failed; exit code 1.
[[noreturn]] void throw_status(const std::string& what, const client::Status& status);

}  // namespace psoloc
