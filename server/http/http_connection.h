#pragma once

// HttpConnection: one HTTP/1.1 client connection. Reads requests with Beast's parser
// under the port's limits, answers each through the Router, keeps the connection
// alive when the client asks, and hands a WebSocket upgrade for a session's stream
// to a StreamViewer. Slow or oversize clients are treated like the gRPC side treats
// them: a request must arrive whole within request_timeout_s (else 408), headers
// beyond max_header_bytes get 431, a body beyond max_body_bytes 413, a malformed
// request 400; each of these closes the connection.
//
// Stream is boost::beast::tcp_stream or boost::beast::ssl_stream<tcp_stream>.

#include <boost/asio/any_io_executor.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/beast/core/flat_buffer.hpp>
#include <boost/beast/http/parser.hpp>
#include <memory>
#include <optional>

#include "server/http/connection_registry.h"
#include "server/http/http_context.h"

namespace psoloc {

template <class Stream>
class HttpConnection final : public Closable,
                             public std::enable_shared_from_this<HttpConnection<Stream>> {
 public:
  HttpConnection(Stream&& stream, HttpContext& ctx);
  ~HttpConnection() override;

  void start();           // after ConnectionRegistry::add
  void close() override;  // any thread

 private:
  void read_request();
  void on_read(boost::beast::error_code ec);
  void upgrade(HttpRequest request);
  void write(HttpResponse response);
  void on_write(boost::beast::error_code ec, bool keep_alive);
  void shutdown();
  void drain(size_t budget);

  boost::asio::any_io_executor executor_;
  Stream stream_;
  HttpContext& ctx_;
  boost::beast::flat_buffer buffer_;
  std::optional<boost::beast::http::request_parser<boost::beast::http::string_body>> parser_;
  std::shared_ptr<HttpResponse> response_;  // alive until its write completes
  // The request deadline: it cancels the read but keeps the socket, so a slow client
  // still gets its 408 (the TCP stream's own expiry, a backstop, would close it).
  boost::asio::steady_timer request_timer_;
  bool timed_out_ = false;
  bool first_request_ = true;
  bool upgraded_ = false;
};

}  // namespace psoloc
