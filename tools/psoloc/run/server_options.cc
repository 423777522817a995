#include "tools/psoloc/run/server_options.h"

#include <fstream>
#include <sstream>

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
  command.add_option("--server", options.address, "Server address host:port")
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
  client::ClientOptions client_options;
  client_options.address = options.address;
  client_options.call_deadline =
      std::chrono::milliseconds(static_cast<int64_t>(options.timeout_s * 1000.0));
  if (!options.token_file.empty()) {
    std::string token = read_file(options.token_file, "--token-file");
    token = token.substr(0, token.find_first_of("\r\n"));
    while (!token.empty() && (token.back() == ' ' || token.back() == '\t')) token.pop_back();
    if (token.empty()) throw CommandError("--token-file: '" + options.token_file + "' is empty");
    client_options.bearer_token = token;
  }
  if (!options.tls_ca.empty())
    client_options.tls_root_cert_pem = read_file(options.tls_ca, "--tls-ca");
  client::StatusOr<std::unique_ptr<client::Client>> client = client::Client::create(client_options);
  if (!client.ok()) throw_status("connect to " + options.address, client.status());
  return std::move(*client);
}

void throw_status(const std::string& what, const client::Status& status) {
  throw CommandError(what + ": " + status.to_string());
}

}  // namespace psoloc
