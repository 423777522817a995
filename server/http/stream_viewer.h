#pragma once

// StreamViewer: one WebSocket client of /api/v1/sessions/{id}/stream. It pushes the
// session's estimates as JSON (api_json.h), at most HttpOptions::viewer_max_rate_hz
// messages a second, always the newest: when the viewer is slower than the session
// (throttle, slow network, a write still in flight), the estimates in between are
// skipped and counted in the next message's "skipped", never queued. The session only
// sets a flag here (estimate_available); the viewer pulls on its own thread. A write
// that takes longer than HttpOptions::write_timeout_s closes the viewer. When the
// session ends the viewer sends {"type": "closed"} and closes normally.
//
// Stream is boost::beast::tcp_stream or boost::beast::ssl_stream<tcp_stream>.

#include <atomic>
#include <boost/asio/steady_timer.hpp>
#include <boost/beast/core/flat_buffer.hpp>
#include <boost/beast/websocket/stream.hpp>
#include <chrono>
#include <memory>
#include <string>

#include "server/http/connection_registry.h"
#include "server/http/http_context.h"
#include "server/http/live_session.h"

namespace psoloc {

template <class Stream>
class StreamViewer final : public EstimateSubscriber,
                           public Closable,
                           public std::enable_shared_from_this<StreamViewer<Stream>> {
 public:
  StreamViewer(Stream&& stream, std::shared_ptr<LiveSession> live, HttpContext& ctx);
  ~StreamViewer() override;

  // Completes the WebSocket handshake for `request`, then streams. The viewer must be
  // registered (ConnectionRegistry::add) by the caller first.
  void run(HttpRequest request);

  void estimate_available() override;  // any thread
  void close() override;               // any thread

 private:
  using Clock = std::chrono::steady_clock;
  void on_accept(boost::beast::error_code ec);
  void read_loop();
  void maybe_send();
  void send(std::string message, bool last);
  void on_write(boost::beast::error_code ec, bool last);
  void fail();

  boost::beast::websocket::stream<Stream> ws_;
  std::shared_ptr<LiveSession> live_;
  HttpContext& ctx_;
  const Clock::duration period_;
  boost::asio::steady_timer throttle_timer_;
  boost::asio::steady_timer write_timer_;
  boost::beast::flat_buffer read_buffer_;
  std::atomic<bool> notified_{false};
  // Below: the viewer's executor only.
  bool open_ = false;
  bool writing_ = false;
  bool pending_ = false;
  bool throttle_armed_ = false;
  bool done_ = false;  // closed, or the closing message was sent
  uint64_t last_index_ = 0;
  Clock::time_point last_send_{};
  std::string out_;
};

}  // namespace psoloc
