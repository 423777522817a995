#include "server/http/http_listener.h"

#include <boost/asio/post.hpp>
#include <boost/asio/strand.hpp>
#include <boost/beast/core/tcp_stream.hpp>
#include <boost/beast/ssl/ssl_stream.hpp>

#include <spdlog/spdlog.h>

#include "core/common/host_port.h"
#include "server/http/http_connection.h"

namespace psoloc {

namespace beast = boost::beast;
using tcp = boost::asio::ip::tcp;

HttpListener::HttpListener(boost::asio::io_context& io, HttpContext& ctx)
    : io_(io), ctx_(ctx), acceptor_(io) {}

Result<int> HttpListener::listen(const std::string& host_port) {
  Result<HostPort> parts = parse_host_port(host_port, "--http");
  if (!parts.ok()) return make_error(parts.error());
  boost::system::error_code ec;
  tcp::resolver resolver(io_);
  const auto endpoints =
      resolver.resolve(parts->host, std::to_string(parts->port),
                       tcp::resolver::passive | tcp::resolver::numeric_service, ec);
  if (ec || endpoints.empty()) {
    return make_error("--http: cannot resolve '" + parts->host + "': " + ec.message());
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
