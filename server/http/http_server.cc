#include "server/http/http_server.h"

#include <fstream>
#include <sstream>

#include <spdlog/spdlog.h>

#include "core/common/host_port.h"
#include "server/http/http_listener.h"

namespace psoloc {

namespace ssl = boost::asio::ssl;

namespace {

Result<std::string> read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return make_error("cannot read " + path.string());
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

Result<std::unique_ptr<ssl::context>> make_tls(const std::filesystem::path& cert,
                                               const std::filesystem::path& key) {
  Result<std::string> cert_pem = read_file(cert);
  if (!cert_pem.ok()) return make_error(cert_pem.error());
  Result<std::string> key_pem = read_file(key);
  if (!key_pem.ok()) return make_error(key_pem.error());
  auto context = std::make_unique<ssl::context>(ssl::context::tls_server);
  context->set_options(ssl::context::default_workarounds | ssl::context::no_sslv2 |
                       ssl::context::no_sslv3 | ssl::context::no_tlsv1 | ssl::context::no_tlsv1_1 |
                       ssl::context::single_dh_use);
  boost::system::error_code ec;
  context->use_certificate_chain(boost::asio::buffer(*cert_pem), ec);
  if (ec) return make_error(cert.string() + " holds no usable PEM certificate: " + ec.message());
  context->use_private_key(boost::asio::buffer(*key_pem), ssl::context::pem, ec);
  if (ec) return make_error(key.string() + " holds no usable PEM private key: " + ec.message());
  return context;
}

}  // namespace

HttpServer::HttpServer(const HttpOptions& options, HttpServerParts parts)
    : options_(options),
      auth_(parts.token),
      router_(RouterContext{parts.maps, parts.sessions, parts.feed, parts.metrics, auth_,
                            std::move(parts.ready), !parts.tls_cert_file.empty()}),
      registry_(options.max_connections, options.max_viewers),
      ctx_{options_, router_, parts.metrics, registry_, nullptr} {}

Result<std::unique_ptr<HttpServer>> HttpServer::start(const HttpOptions& options,
                                                      HttpServerParts parts) {
  const bool has_cert = !parts.tls_cert_file.empty();
  const bool has_key = !parts.tls_key_file.empty();
  if (has_cert != has_key) return make_error("TLS needs both --tls-cert and --tls-key");
  std::unique_ptr<ssl::context> tls;
  if (has_cert) {
    Result<std::unique_ptr<ssl::context>> made = make_tls(parts.tls_cert_file, parts.tls_key_file);
    if (!made.ok()) return make_error("--http: " + made.error());
    tls = std::move(made).value();
  }
  std::unique_ptr<HttpServer> server(new HttpServer(options, std::move(parts)));
  server->tls_ = std::move(tls);
  server->ctx_.tls = server->tls_.get();
  server->listener_ = std::make_shared<HttpListener>(server->io_, server->ctx_);
  Result<int> port = server->listener_->listen(options.listen);
  if (!port.ok()) return make_error(port.error());
  server->port_ = *port;
  server->address_ = with_port(options.listen, static_cast<uint16_t>(*port));
  server->listener_->start();
  server->running_ = true;
  server->thread_ = std::thread([io = &server->io_] {
    auto guard = boost::asio::make_work_guard(*io);
    io->run();
  });
  return server;
}

HttpServer::~HttpServer() { stop(); }

void HttpServer::stop() {
  if (!running_) return;
  running_ = false;
  listener_->stop();
  registry_.close_all();
  // The closes above are posted to the I/O thread; stop it once they had their turn.
  boost::asio::post(io_, [this] { io_.stop(); });
  thread_.join();
  listener_.reset();
  spdlog::info("psoloc-server: http stopped");
}

}  // namespace psoloc
