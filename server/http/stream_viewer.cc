#include "server/http/stream_viewer.h"

#include <boost/asio/post.hpp>
#include <boost/beast/core/tcp_stream.hpp>
#include <boost/beast/ssl/ssl_stream.hpp>
#include <boost/beast/websocket/ssl.hpp>

#include <spdlog/spdlog.h>

#include "server/http/api_json.h"
#include "server/http/server_metrics.h"

namespace psoloc {

namespace beast = boost::beast;
namespace websocket = boost::beast::websocket;

template <class Stream>
StreamViewer<Stream>::StreamViewer(Stream&& stream, std::shared_ptr<LiveSession> live,
                                   HttpContext& ctx)
    : ws_(std::move(stream)),
      live_(std::move(live)),
      ctx_(ctx),
      period_(std::chrono::duration_cast<Clock::duration>(
          std::chrono::duration<double>(1.0 / std::max(ctx.options.viewer_max_rate_hz, 0.01)))),
      throttle_timer_(ws_.get_executor()),
      write_timer_(ws_.get_executor()) {
  ctx_.metrics.viewers.add(1.0);
}

template <class Stream>
StreamViewer<Stream>::~StreamViewer() {
  live_->unsubscribe(this);
  ctx_.metrics.viewers.add(-1.0);
  ctx_.registry.remove(this);
}

template <class Stream>
void StreamViewer<Stream>::run(HttpRequest request) {
  // The websocket stream runs its own timers: the TCP stream's must be off.
  beast::get_lowest_layer(ws_).expires_never();
  // A bounded kernel buffer (a few messages), so a viewer that stops reading blocks a
  // write soon and meets the write timeout, instead of parking megabytes per socket.
  beast::error_code ignored;
  beast::get_lowest_layer(ws_).socket().set_option(
      boost::asio::socket_base::send_buffer_size(256 * 1024), ignored);
  websocket::stream_base::timeout timeout{};
  timeout.handshake_timeout = std::chrono::duration_cast<websocket::stream_base::duration>(
      std::chrono::duration<double>(ctx_.options.request_timeout_s));
  // A viewer that answers nothing (not even the pings sent at half this) is gone.
  timeout.idle_timeout = std::chrono::seconds(30);
  timeout.keep_alive_pings = true;
  ws_.set_option(timeout);
  ws_.set_option(websocket::stream_base::decorator(
      [](websocket::response_type& response) { response.set("Server", "psoloc-server"); }));
  ws_.read_message_max(4096);  // viewers have nothing to say
  ws_.async_accept(
      request, [self = this->shared_from_this()](beast::error_code ec) { self->on_accept(ec); });
}

template <class Stream>
void StreamViewer<Stream>::on_accept(beast::error_code ec) {
  if (ec) {
    spdlog::debug("http: stream handshake failed: {}", ec.message());
    return;
  }
  open_ = true;
  spdlog::info("http: viewer on session={}", live_->id());
  live_->subscribe(this->shared_from_this());
  read_loop();
  maybe_send();  // the latest estimate at once
}

template <class Stream>
void StreamViewer<Stream>::read_loop() {
  ws_.async_read(read_buffer_, [self = this->shared_from_this()](beast::error_code ec, size_t) {
    if (ec) {
      self->fail();  // closed by the viewer, timed out, or a protocol error
      return;
    }
    self->read_buffer_.consume(self->read_buffer_.size());  // ignored
    self->read_loop();
  });
}

template <class Stream>
void StreamViewer<Stream>::estimate_available() {
  // At most one wake-up in flight, however fast the session is.
  if (notified_.exchange(true)) return;
  boost::asio::post(ws_.get_executor(), [self = this->shared_from_this()] {
    self->notified_.store(false);
    self->maybe_send();
  });
}

template <class Stream>
void StreamViewer<Stream>::maybe_send() {
  if (!open_ || done_) return;
  if (writing_) {
    pending_ = true;
    return;
  }
  const std::optional<LiveEstimate> latest = live_->latest();
  const bool fresh = latest.has_value() && latest->index != last_index_;
  if (!fresh) {
    if (live_->is_closed()) send(closed_message(live_->id()), true);
    return;
  }
  const Clock::time_point now = Clock::now();
  if (last_index_ != 0 && now - last_send_ < period_) {
    if (!throttle_armed_) {
      throttle_armed_ = true;
      throttle_timer_.expires_at(last_send_ + period_);
      throttle_timer_.async_wait([self = this->shared_from_this()](beast::error_code ec) {
        self->throttle_armed_ = false;
        if (!ec) self->maybe_send();
      });
    }
    return;
  }
  const uint64_t skipped = last_index_ == 0 ? 0 : latest->index - last_index_ - 1;
  ctx_.metrics.viewer_skipped.inc(skipped);
  last_index_ = latest->index;
  last_send_ = now;
  send(estimate_message(live_->id(), *latest, skipped, live_->stats()), false);
}

template <class Stream>
void StreamViewer<Stream>::send(std::string message, bool last) {
  out_ = std::move(message);
  writing_ = true;
  if (last) done_ = true;
  write_timer_.expires_after(std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(ctx_.options.write_timeout_s)));
  write_timer_.async_wait([weak = this->weak_from_this()](beast::error_code ec) {
    if (ec) return;  // the write finished first
    if (auto self = weak.lock()) {
      spdlog::info("http: viewer on session={} too slow (write timeout); closing",
                   self->live_->id());
      self->fail();
    }
  });
  ws_.text(true);
  ws_.async_write(boost::asio::buffer(out_),
                  [self = this->shared_from_this(), last](beast::error_code ec, size_t) {
                    self->on_write(ec, last);
                  });
}

template <class Stream>
void StreamViewer<Stream>::on_write(beast::error_code ec, bool last) {
  writing_ = false;
  write_timer_.cancel();
  if (ec) {
    fail();
    return;
  }
  ctx_.metrics.viewer_messages.inc();
  if (last) {
    ws_.async_close(websocket::close_reason(websocket::close_code::normal, "session closed"),
                    [self = this->shared_from_this()](beast::error_code) { self->fail(); });
    return;
  }
  if (pending_ || live_->is_closed()) {  // a newer estimate, or the closing message
    pending_ = false;
    maybe_send();
  }
}

template <class Stream>
void StreamViewer<Stream>::fail() {
  // Ends every pending operation; the last handler to finish releases the viewer.
  open_ = false;
  done_ = true;
  throttle_timer_.cancel();
  write_timer_.cancel();
  beast::error_code ignored;
  beast::get_lowest_layer(ws_).socket().close(ignored);
}

template <class Stream>
void StreamViewer<Stream>::close() {
  boost::asio::post(ws_.get_executor(), [self = this->shared_from_this()] { self->fail(); });
}

template class StreamViewer<beast::tcp_stream>;
template class StreamViewer<beast::ssl_stream<beast::tcp_stream>>;

}  // namespace psoloc
