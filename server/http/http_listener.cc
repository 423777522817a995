#include "server/http/http_listener.h"

#include <boost/asio/post.hpp>
#include <boost/asio/strand.hpp>
#include <boost/beast/core/tcp_stream.hpp>
#include <boost/beast/ssl/ssl_stream.hpp>

#include <spdlog/spdlog.h>

#include "server/http/http_connection.h"

namespace psoloc {

namespace beast = boost::beast;
using tcp = boost::asio::ip::tcp;

Result<std::pair<std::string, uint16_t>> split_host_port(const std::string& host_port) {
  const size_t colon = host_port.rfind(':');
  if (colon == std::string::npos || colon + 1 == host_port.size()) {
    return make_error("'" + host_port + "' is not host:port");
  }
  std::string host = host_port.substr(0, colon);
  const std::string port_text = host_port.substr(colon + 1);
  if (host.size() >= 2 && host.front() == '[' && host.back() == ']') {
    host = host.substr(1, host.size() - 2);
  }
  if (host.empty()) return make_error("'" + host_port + "' has no host");
  if (port_text.size() > 5 || port_text.find_first_not_of("0123456789") != std::string::npos) {
    return make_error("port '" + port_text + "' of '" + host_port + "' is not a number in 0-65535");
  }
  const int port = std::stoi(port_text);
  if (port > 65535) {
    return make_error("port " + port_text + " of '" + host_port + "' is out of range 0-65535");
  }
  return std::pair<std::string, uint16_t>{host, static_cast<uint16_t>(port)};
}

HttpListener::HttpListener(boost::asio::io_context& io, HttpContext& ctx)
    : io_(io), ctx_(ctx), acceptor_(io) {}

Result<int> HttpListener::listen(const std::string& host_port) {
  Result<std::pair<std::string, uint16_t>> parts = split_host_port(host_port);
  if (!parts.ok()) return make_error("--http: " + parts.error());
  boost::system::error_code ec;
  tcp::resolver resolver(io_);
  const auto endpoints =
      resolver.resolve(parts->first, std::to_string(parts->second),
                       tcp::resolver::passive | tcp::resolver::numeric_service, ec);
  if (ec || endpoints.empty()) {
    return make_error("--http: cannot resolve '" + parts->first + "': " + ec.message());
  }
  const tcp::endpoint endpoint = endpoints.begin()->endpoint();
  acceptor_.open(endpoint.protocol(), ec);
  // SO_REUSEADDR (not SO_REUSEPORT): a restart binds despite TIME_WAIT sockets, but a
  // second server on the same port is refused.
  if (!ec) acceptor_.set_option(tcp::acceptor::reuse_address(true), ec);
  if (!ec) acceptor_.bind(endpoint, ec);
  if (!ec) acceptor_.listen(boost::asio::socket_base::max_listen_connections, ec);
  if (ec) return make_error("--http: cannot listen on " + host_port + ": " + ec.message());
  return static_cast<int>(acceptor_.local_endpoint().port());
}

void HttpListener::start() { accept(); }

void HttpListener::accept() {
  acceptor_.async_accept(io_, [self = shared_from_this()](boost::system::error_code ec,
                                                          tcp::socket socket) {
    if (ec) {
      if (ec == boost::asio::error::operation_aborted) return;  // stopped
      spdlog::warn("http: accept failed: {}", ec.message());
    } else {
      beast::tcp_stream stream(std::move(socket));
      std::shared_ptr<Closable> connection;
      std::function<void()> start;
      if (self->ctx_.tls != nullptr) {
        auto tls = std::make_shared<HttpConnection<beast::ssl_stream<beast::tcp_stream>>>(
            beast::ssl_stream<beast::tcp_stream>(std::move(stream), *self->ctx_.tls), self->ctx_);
        connection = tls;
        start = [tls] { tls->start(); };
      } else {
        auto plain =
            std::make_shared<HttpConnection<beast::tcp_stream>>(std::move(stream), self->ctx_);
        connection = plain;
        start = [plain] { plain->start(); };
      }
      if (self->ctx_.registry.add(connection, false)) {
        start();
      } else {
        spdlog::warn("http: connection refused: {} connections are open (the limit)",
                     self->ctx_.options.max_connections);
      }  // else the connection (and its socket) is released here
    }
    self->accept();
  });
}

void HttpListener::stop() {
  boost::asio::post(io_, [self = shared_from_this()] {
    boost::system::error_code ignored;
    self->acceptor_.close(ignored);
  });
}

}  // namespace psoloc
