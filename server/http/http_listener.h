#pragma once

// HttpListener: accepts TCP connections on the HTTP port and starts an HttpConnection
// (plain, or TLS when the context has one) for each, up to max_connections; beyond,
// the new socket is closed at once.

#include <boost/asio/ip/tcp.hpp>
#include <memory>
#include <string>

#include "core/common/result.h"
#include "server/http/http_context.h"

namespace psoloc {

class HttpListener : public std::enable_shared_from_this<HttpListener> {
 public:
  HttpListener(boost::asio::io_context& io, HttpContext& ctx);

  // Binds "host:port" (host a name, an IPv4 address or a bracketed IPv6 one; port
  // 0 picks one). Returns the bound port.
  Result<int> listen(const std::string& host_port);
  void start();  // accepts until stop()
  void stop();   // any thread

 private:
  void accept();

  boost::asio::io_context& io_;
  HttpContext& ctx_;
  boost::asio::ip::tcp::acceptor acceptor_;
};

}  // namespace psoloc
