#include "tools/psoloc/run/server_options.h"

#include <fstream>
#include <sstream>

#include "core/common/host_port.h"
#include "core/io/pem_file.h"
#include "tools/psoloc/run/command_error.h"

namespace psoloc {
namespace {

std::string read_file(const std::string& path, const std::string& flag) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CommandError(flag + ": cannot read '" + path + "'");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

void add_server_options(CLI::App& command, ConnectionOptions& options) {
  command
      .add_option(
          "--server", options.address,
          "Server address host:port (port " + std::to_string(kDefaultServerPort) + " when omitted)")
      ->capture_default_str();
  command.add_option("--token-file", options.token_file, "File holding the bearer token")
      ->check(CLI::ExistingFile);
  command.add_option("--tls-ca", options.tls_ca, "PEM root certificates: connect with TLS")
      ->check(CLI::ExistingFile);
  command.add_option("--timeout", options.timeout_s, "Deadline of each unary call, s")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
}

std::unique_ptr<client::Client> connect_client(const ConnectionOptions& options) {
  // Validated here, not by gRPC: "localhost" alone would mean port 443 to it, and
  // "host:99999" would wrap.
  Result<HostPort> address = parse_host_port(options.address, "--server", kDefaultServerPort);
  if (!address.ok()) throw CommandError(address.error());
  client::ClientOptions client_options;
  client_options.address = address->to_string();
  client_options.call_deadline =
      std::chrono::milliseconds(static_cast<int64_t>(options.timeout_s * 1000.0));
  if (!options.token_file.empty()) {
    std::string token = read_file(options.token_file, "--token-file");
    token = token.substr(0, token.find_first_of("\r\n"));
    while (!token.empty() && (token.back() == ' ' || token.back() == '\t')) token.pop_back();
    if (token.empty()) throw CommandError("--token-file: '" + options.token_file + "' is empty");
    client_options.bearer_token = token;
  }
  if (!options.tls_ca.empty()) {
    Result<std::string> pem = read_pem_file(options.tls_ca, PemKind::kCertificate, "--tls-ca");
    if (!pem.ok()) throw CommandError(pem.error());
    client_options.tls_root_cert_pem = *pem;
  }
  client::StatusOr<std::unique_ptr<client::Client>> client = client::Client::create(client_options);
  if (!client.ok()) throw_status("connect to " + client_options.address, client.status());
  return std::move(*client);
}

void throw_status(const std::string& what, const client::Status& status) {
  throw CommandError(what + ": " + status.to_string());
}

}  // namespace psoloc
