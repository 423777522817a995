#pragma once

// A small synchronous HTTP / WebSocket client (Boost.Beast) for the HTTP port's tests.

#include <boost/asio/connect.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <chrono>
#include <optional>
#include <string>

namespace psoloc::testing {

namespace beast = boost::beast;
namespace http = boost::beast::http;
namespace websocket = boost::beast::websocket;
using tcp = boost::asio::ip::tcp;

struct HttpReply {
  int status = 0;
  std::string body;
  http::response<http::string_body> message;
  std::string header(http::field f) const { return std::string(message[f]); }
};

// One request on a fresh connection to 127.0.0.1:port.
inline HttpReply http_request(
    int port, http::verb verb, const std::string& target, const std::string& body = {},
    std::initializer_list<std::pair<std::string, std::string>> headers = {}) {
  boost::asio::io_context io;
  beast::tcp_stream stream(io);
  stream.expires_after(std::chrono::seconds(20));
  stream.connect(
      tcp::endpoint(boost::asio::ip::make_address("127.0.0.1"), static_cast<unsigned short>(port)));
  http::request<http::string_body> request{verb, target, 11};
  request.set(http::field::host, "127.0.0.1:" + std::to_string(port));
  for (const auto& [name, value] : headers) request.set(name, value);
  if (!body.empty()) {
    request.set(http::field::content_type, "application/x-www-form-urlencoded");
    request.body() = body;
  }
  request.prepare_payload();
  http::write(stream, request);
  beast::flat_buffer buffer;
  HttpReply reply;
  http::response_parser<http::string_body> parser;
  parser.body_limit(64 << 20);
  if (verb == http::verb::head) parser.skip(true);
  http::read(stream, buffer, parser);
  reply.message = parser.release();
  reply.status = static_cast<int>(reply.message.result_int());
  reply.body = reply.message.body();
  return reply;
}

inline HttpReply http_get(int port, const std::string& target,
                          std::initializer_list<std::pair<std::string, std::string>> headers = {}) {
  return http_request(port, http::verb::get, target, {}, headers);
}

// Sends raw bytes and returns what the server answers until it closes (or 20 s).
inline std::string raw_exchange(int port, const std::string& bytes) {
  boost::asio::io_context io;
  beast::tcp_stream stream(io);
  stream.expires_after(std::chrono::seconds(20));
  stream.connect(
      tcp::endpoint(boost::asio::ip::make_address("127.0.0.1"), static_cast<unsigned short>(port)));
  beast::error_code ec;
  // The server may answer (and stop reading) before all of an oversize request is sent.
  boost::asio::write(stream.socket(), boost::asio::buffer(bytes), ec);
  std::string out;
  char chunk[4096];
  while (true) {
    const size_t n = stream.read_some(boost::asio::buffer(chunk), ec);
    out.append(chunk, n);
    if (ec) break;
  }
  return out;
}

// A WebSocket client of a session's stream.
class StreamClient {
 public:
  StreamClient(int port, const std::string& session_id,
               std::initializer_list<std::pair<std::string, std::string>> headers = {})
      : ws_(io_) {
    beast::get_lowest_layer(ws_).expires_after(std::chrono::seconds(20));
    beast::get_lowest_layer(ws_).connect(tcp::endpoint(boost::asio::ip::make_address("127.0.0.1"),
                                                       static_cast<unsigned short>(port)));
    std::vector<std::pair<std::string, std::string>> extra(headers);
    ws_.set_option(websocket::stream_base::decorator([extra](websocket::request_type& request) {
      for (const auto& [name, value] : extra) request.set(name, value);
    }));
    beast::get_lowest_layer(ws_).expires_never();
    ws_.handshake(response_, "127.0.0.1:" + std::to_string(port),
                  "/api/v1/sessions/" + session_id + "/stream", handshake_error_);
  }
  bool connected() const { return !handshake_error_; }
  int handshake_status() const { return static_cast<int>(response_.result_int()); }

  // The next text message, or nullopt when the stream ended (or nothing came in 20 s).
  std::optional<std::string> read() {
    beast::flat_buffer buffer;
    beast::error_code ec;
    ws_.read(buffer, ec);
    if (ec) return std::nullopt;
    return beast::buffers_to_string(buffer.data());
  }
  websocket::close_reason close_reason() const { return ws_.reason(); }

 private:
  boost::asio::io_context io_;
  websocket::stream<beast::tcp_stream> ws_;
  websocket::response_type response_;
  beast::error_code handshake_error_;
};

// A JSON number field's value in a flat message ("sequence":12 -> 12), or -1.
inline double json_number(const std::string& json, const std::string& key) {
  const std::string needle = "\"" + key + "\":";
  const size_t at = json.find(needle);
  if (at == std::string::npos) return -1;
  return std::stod(json.substr(at + needle.size()));
}

}  // namespace psoloc::testing
