#include "server/http/http_connection.h"

#include <array>
#include <boost/asio/post.hpp>
#include <boost/beast/core/tcp_stream.hpp>
#include <boost/beast/http/error.hpp>
#include <boost/beast/http/read.hpp>
#include <boost/beast/http/write.hpp>
#include <boost/beast/ssl/ssl_stream.hpp>
#include <boost/beast/websocket/rfc6455.hpp>
#include <type_traits>

#include <spdlog/spdlog.h>

#include "server/http/api_json.h"
#include "server/http/server_metrics.h"
#include "server/http/stream_viewer.h"

namespace psoloc {

namespace beast = boost::beast;
namespace http = boost::beast::http;

namespace {

template <class Stream>
constexpr bool kIsTls = !std::is_same_v<Stream, beast::tcp_stream>;

std::chrono::steady_clock::duration seconds(double s) {
  return std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(s));
}

// The answer to a request that could not be read: it closes the connection.
HttpResponse refusal(http::status status, const std::string& message) {
  HttpRequest request;
  request.version(11);
  request.keep_alive(false);
  return make_response(request, status, "application/json", error_document(message));
}

}  // namespace

template <class Stream>
HttpConnection<Stream>::HttpConnection(Stream&& stream, HttpContext& ctx)
    : executor_(beast::get_lowest_layer(stream).get_executor()),
      stream_(std::move(stream)),
      ctx_(ctx),
      buffer_(ctx.options.max_header_bytes + ctx.options.max_body_bytes),
      request_timer_(executor_) {}

template <class Stream>
HttpConnection<Stream>::~HttpConnection() {
  ctx_.registry.remove(this);
}

template <class Stream>
void HttpConnection<Stream>::start() {
  if constexpr (kIsTls<Stream>) {
    beast::get_lowest_layer(stream_).expires_after(seconds(ctx_.options.request_timeout_s));
    stream_.async_handshake(boost::asio::ssl::stream_base::server,
                            [self = this->shared_from_this()](beast::error_code ec) {
                              if (ec) {
                                spdlog::debug("http: TLS handshake failed: {}", ec.message());
                                return;
                              }
                              self->read_request();
                            });
  } else {
    read_request();
  }
}

template <class Stream>
void HttpConnection<Stream>::read_request() {
  parser_.emplace();
  parser_->header_limit(ctx_.options.max_header_bytes);
  parser_->body_limit(ctx_.options.max_body_bytes);
  // The first request must come whole within the request timeout; later ones on a
  // kept-alive connection may wait the keep-alive timeout.
  const double limit_s =
      first_request_ ? ctx_.options.request_timeout_s : ctx_.options.keep_alive_timeout_s;
  beast::get_lowest_layer(stream_).expires_after(seconds(limit_s + 5.0));
  timed_out_ = false;
  request_timer_.expires_after(seconds(limit_s));
  request_timer_.async_wait([weak = this->weak_from_this()](beast::error_code ec) {
    auto self = weak.lock();
    if (ec || self == nullptr) return;
    self->timed_out_ = true;
    beast::error_code ignored;
    beast::get_lowest_layer(self->stream_).socket().cancel(ignored);
  });
  http::async_read(stream_, buffer_, *parser_,
                   [self = this->shared_from_this()](beast::error_code ec, size_t) {
                     self->request_timer_.cancel();
                     self->on_read(ec);
                   });
}

template <class Stream>
void HttpConnection<Stream>::on_read(beast::error_code ec) {
  if (timed_out_ || ec == beast::error::timeout) {
    // Silence on an idle keep-alive connection is normal; half a request is not. (On
    // TLS the aborted read leaves the session unusable: it is just closed.)
    if (!kIsTls<Stream> && (parser_->got_some() || buffer_.size() > 0)) {
      write(refusal(http::status::request_timeout,
                    "the request did not arrive within " +
                        std::to_string(ctx_.options.request_timeout_s) + " s"));
    } else {
      shutdown();
    }
    return;
  }
  if (ec == http::error::end_of_stream || ec == boost::asio::error::operation_aborted) {
    shutdown();
    return;
  }
  if (ec == http::error::header_limit || ec == http::error::buffer_overflow) {
    write(refusal(
        http::status::request_header_fields_too_large,
        "request headers exceed " + std::to_string(ctx_.options.max_header_bytes) + " bytes"));
    return;
  }
  if (ec == http::error::body_limit) {
    write(
        refusal(http::status::payload_too_large,
                "request body exceeds " + std::to_string(ctx_.options.max_body_bytes) + " bytes"));
    return;
  }
  if (ec.category() == http::make_error_code(http::error::bad_target).category()) {
    write(refusal(http::status::bad_request, "malformed HTTP request: " + ec.message()));
    return;
  }
  if (ec) {
    spdlog::debug("http: read failed: {}", ec.message());
    return;  // reset by the peer etc.: nothing to answer
  }
  first_request_ = false;
  HttpRequest request = parser_->release();
  if (beast::websocket::is_upgrade(request)) {
    upgrade(std::move(request));
    return;
  }
  write(ctx_.router.handle(request));
}

template <class Stream>
void HttpConnection<Stream>::upgrade(HttpRequest request) {
  auto verdict = ctx_.router.authorize_stream(request);
  if (auto* refused = std::get_if<HttpResponse>(&verdict)) {
    ctx_.metrics.count_http_request(static_cast<int>(refused->result_int()));
    refused->keep_alive(false);
    write(std::move(*refused));
    return;
  }
  if (!ctx_.registry.viewer_slot_free()) {
    write(refusal(
        http::status::service_unavailable,
        "too many viewers: " + std::to_string(ctx_.options.max_viewers) + " are connected"));
    return;
  }
  ctx_.metrics.count_http_request(101);
  upgraded_ = true;
  auto viewer = std::make_shared<StreamViewer<Stream>>(
      std::move(stream_), std::move(std::get<std::shared_ptr<LiveSession>>(verdict)), ctx_);
  if (!ctx_.registry.add(viewer, true)) return;  // shutting down
  viewer->run(std::move(request));
}

template <class Stream>
void HttpConnection<Stream>::write(HttpResponse response) {
  response_ = std::make_shared<HttpResponse>(std::move(response));
  const bool keep_alive = response_->keep_alive();
  beast::get_lowest_layer(stream_).expires_after(seconds(ctx_.options.write_timeout_s));
  http::async_write(stream_, *response_,
                    [self = this->shared_from_this(), keep_alive](beast::error_code ec, size_t) {
                      self->on_write(ec, keep_alive);
                    });
}

template <class Stream>
void HttpConnection<Stream>::on_write(beast::error_code ec, bool keep_alive) {
  response_.reset();
  if (ec) {
    spdlog::debug("http: write failed: {}", ec.message());
    return;
  }
  if (!keep_alive) {
    shutdown();
    return;
  }
  read_request();
}

template <class Stream>
void HttpConnection<Stream>::shutdown() {
  beast::error_code ignored;
  if constexpr (kIsTls<Stream>) {
    beast::get_lowest_layer(stream_).expires_after(std::chrono::seconds(2));
    stream_.async_shutdown([self = this->shared_from_this()](beast::error_code) {
      beast::error_code ignored_too;
      beast::get_lowest_layer(self->stream_).socket().close(ignored_too);
    });
  } else {
    // A lingering close: stop sending, then drain what the client still sends (for at
    // most 2 s and 64 kB), so closing with unread bytes does not reset the connection
    // before the client has read our answer (a 413 to a large upload, say).
    stream_.socket().shutdown(boost::asio::ip::tcp::socket::shutdown_send, ignored);
    stream_.expires_after(std::chrono::seconds(2));
    drain(64 * 1024);
  }
}

template <class Stream>
void HttpConnection<Stream>::drain(size_t budget) {
  if constexpr (!kIsTls<Stream>) {
    auto scratch = std::make_shared<std::array<char, 4096>>();
    stream_.async_read_some(
        boost::asio::buffer(*scratch),
        [self = this->shared_from_this(), scratch, budget](beast::error_code ec, size_t n) {
          if (ec || n >= budget) {
            beast::error_code ignored;
            self->stream_.socket().close(ignored);
            return;
          }
          self->drain(budget - n);
        });
  }
}

template <class Stream>
void HttpConnection<Stream>::close() {
  // executor_, not the stream's: after an upgrade the stream is moved out.
  boost::asio::post(executor_, [self = this->shared_from_this()] {
    if (self->upgraded_) return;  // the viewer owns the socket now
    beast::error_code ignored;
    beast::get_lowest_layer(self->stream_).socket().close(ignored);
  });
}

template class HttpConnection<beast::tcp_stream>;
template class HttpConnection<beast::ssl_stream<beast::tcp_stream>>;

}  // namespace psoloc
