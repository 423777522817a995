// The HTTP port of an in-process PsolocServer, over real sockets: the estimate stream
// (order, throttle, a viewer that does not read), the limits on slow and oversize
// clients, the token and TLS.

// GCC 12's -Wnull-dereference false positive inside Boost.Asio's scheduler, as in
// server/CMakeLists.txt: this file runs io_contexts of its own.
#pragma GCC diagnostic ignored "-Wnull-dereference"

#include "server/http/http_server.h"

#include <gtest/gtest.h>

#include <sys/socket.h>

#include <boost/asio/ssl.hpp>
#include <boost/beast/ssl.hpp>
#include <cstdlib>
#include <fstream>
#include <thread>

#include "tests/server/http/http_test_client.h"
#include "tests/server/server_test_support.h"

namespace psoloc {
namespace {

using testing::FakeLog;
using testing::ServerHarness;

ServerOptions http_options(const std::shared_ptr<FakeLog>& log) {
  ServerOptions options;
  options.localizer_factory = testing::fake_factory(log);
  options.http.listen = "127.0.0.1:0";
  return options;
}

// Streams n scans (beams each) into the session in lockstep, as fast as the session
// answers (so none is coalesced); returns how many estimates came back.
int stream_scans(ServerHarness& h, const std::string& id, int n, int beams = 8) {
  grpc::ClientContext context;
  auto stream = h.sessions().Localize(&context);
  int received = 0;
  v1::PoseEstimate estimate;
  for (int i = 1; i <= n; ++i) {
    v1::LocalizeRequest request = testing::localize_request(id, static_cast<uint64_t>(i), 0.01);
    *request.mutable_scan() = testing::simple_scan(beams);
    if (!stream->Write(request) || !stream->Read(&estimate)) break;
    ++received;
  }
  stream->WritesDone();
  while (stream->Read(&estimate)) ++received;
  EXPECT_TRUE(stream->Finish().ok());
  return received;
}

double metric_value(int port, const std::string& line_prefix) {
  const std::string text = testing::http_get(port, "/metrics").body;
  const size_t at = text.find("\n" + line_prefix + " ");
  return at == std::string::npos ? -1.0 : std::stod(text.substr(at + line_prefix.size() + 2));
}

TEST(HttpServer, StreamsEstimatesInOrderAtMostTwentyPerSecondAndCountsTheSkipped) {
  auto log = std::make_shared<FakeLog>();
  ServerHarness h(http_options(log));
  ASSERT_TRUE(h.ok()) << h.error();
  const int port = h.server().http_port();
  ASSERT_GT(port, 0);
  ASSERT_TRUE(h.put_map(testing::room_map("room")).ok());
  const std::string id = h.create_session("room");

  testing::StreamClient viewer(port, id);
  ASSERT_TRUE(viewer.connected()) << viewer.handshake_status();
  const auto connected = std::chrono::steady_clock::now();
  constexpr int kScans = 200;
  std::vector<std::string> messages;
  std::vector<std::chrono::steady_clock::time_point> arrivals;
  std::thread reader([&] {
    while (std::optional<std::string> m = viewer.read()) {
      messages.push_back(*m);
      arrivals.push_back(std::chrono::steady_clock::now());
      if (testing::json_number(*m, "sequence") == kScans) break;
    }
  });
  EXPECT_EQ(stream_scans(h, id, kScans), kScans);
  reader.join();

  ASSERT_GE(messages.size(), 2U);
  EXPECT_EQ(testing::json_number(messages.back(), "sequence"), kScans);  // the last always arrives
  double previous_sequence = 0;
  double previous_index = 0;
  double skipped = 0;
  for (const std::string& m : messages) {
    EXPECT_NE(m.find(R"("type":"estimate")"), std::string::npos);
    EXPECT_NE(m.find(R"("status":"LOCALIZED")"), std::string::npos);
    const double sequence = testing::json_number(m, "sequence");
    const double index = testing::json_number(m, "index");
    EXPECT_GT(sequence, previous_sequence);
    EXPECT_GT(index, previous_index);
    // Every estimate between two messages is counted in the second one's "skipped".
    if (previous_index > 0) {
      EXPECT_EQ(testing::json_number(m, "skipped"), index - previous_index - 1);
    }
    skipped += testing::json_number(m, "skipped");
    previous_sequence = sequence;
    previous_index = index;
  }
  EXPECT_EQ(static_cast<double>(messages.size()) + skipped,
            previous_index - testing::json_number(messages.front(), "index") + 1);
  // 20 Hz at most: every message was sent between the connection and the last arrival,
  // at least 50 ms apart (network delays only lengthen that span).
  const double span_s = std::chrono::duration<double>(arrivals.back() - connected).count();
  EXPECT_LE(static_cast<double>(messages.size()), 1.0 + 20.0 * span_s) << span_s << " s";
  EXPECT_EQ(metric_value(port, "psoloc_http_viewers"), 1.0);
}

TEST(HttpServer, AViewerThatDoesNotReadLosesMessagesNotTheRobot) {
  auto log = std::make_shared<FakeLog>();
  ServerOptions options = http_options(log);
  options.http.write_timeout_s = 1.0;
  ServerHarness h(options);
  ASSERT_TRUE(h.ok()) << h.error();
  const int port = h.server().http_port();
  ASSERT_TRUE(h.put_map(testing::room_map("room")).ok());
  const std::string id = h.create_session("room");

  // A WebSocket handshake, then never a read, with a tiny receive buffer.
  boost::asio::io_context io;
  testing::tcp::socket socket(io);
  socket.open(testing::tcp::v4());
  socket.set_option(boost::asio::socket_base::receive_buffer_size(2048));
  socket.connect({boost::asio::ip::make_address("127.0.0.1"), static_cast<unsigned short>(port)});
  const std::string upgrade =
      "GET /api/v1/sessions/" + id +
      "/stream HTTP/1.1\r\nHost: 127.0.0.1\r\nUpgrade: websocket\r\n"
      "Connection: Upgrade\r\nSec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\n"
      "Sec-WebSocket-Version: 13\r\n\r\n";
  boost::asio::write(socket, boost::asio::buffer(upgrade));
  ASSERT_TRUE(
      testing::eventually([&] { return metric_value(port, "psoloc_http_viewers") == 1.0; }));

  // Big scans (~60 kB messages) fill the viewer's socket within a few messages; the
  // session must not notice, and the stuck write closes the viewer after its timeout.
  int sent = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (metric_value(port, "psoloc_http_viewers") != 0.0 &&
         std::chrono::steady_clock::now() < deadline) {
    EXPECT_EQ(stream_scans(h, id, 50, 16000), 50);
    sent += 50;
  }
  EXPECT_EQ(metric_value(port, "psoloc_http_viewers"), 0.0) << "the stuck viewer was not closed";
  EXPECT_GT(metric_value(port, "psoloc_http_viewer_skipped_total"), 0.0);
  const v1::SessionInfo info = h.get_session(id);
  EXPECT_EQ(info.counters().answered(), static_cast<uint64_t>(sent));
  EXPECT_EQ(info.counters().dropped(), 0U);
}

TEST(HttpServer, TheStreamEndsWithAClosedMessageWhenTheSessionCloses) {
  auto log = std::make_shared<FakeLog>();
  ServerHarness h(http_options(log));
  ASSERT_TRUE(h.ok()) << h.error();
  ASSERT_TRUE(h.put_map(testing::room_map("room")).ok());
  const std::string id = h.create_session("room");
  testing::StreamClient viewer(h.server().http_port(), id);
  ASSERT_TRUE(viewer.connected());
  EXPECT_EQ(stream_scans(h, id, 3), 3);
  grpc::ClientContext context;
  v1::CloseSessionRequest request;
  request.set_id(id);
  v1::CloseSessionResponse response;
  ASSERT_TRUE(h.sessions().CloseSession(&context, request, &response).ok());
  std::optional<std::string> last;
  while (std::optional<std::string> m = viewer.read()) last = m;
  ASSERT_TRUE(last.has_value());
  EXPECT_EQ(*last, R"({"type":"closed","session":")" + id + R"("})");
  EXPECT_EQ(viewer.close_reason().code, testing::websocket::close_code::normal);
}

TEST(HttpServer, SlowOversizeAndMalformedRequestsGetAnAnswerAndTheServerKeepsServing) {
  auto log = std::make_shared<FakeLog>();
  ServerOptions options = http_options(log);
  options.http.request_timeout_s = 0.5;
  ServerHarness h(options);
  ASSERT_TRUE(h.ok()) << h.error();
  const int port = h.server().http_port();

  const std::string huge_header =
      "GET / HTTP/1.1\r\nHost: x\r\nX-Big: " + std::string(20000, 'a') + "\r\n\r\n";
  EXPECT_EQ(testing::raw_exchange(port, huge_header).rfind("HTTP/1.1 431", 0), 0U);
  const std::string big_body = "POST /login HTTP/1.1\r\nHost: x\r\nContent-Length: 100000\r\n\r\n" +
                               std::string(100000, 'a');
  EXPECT_EQ(testing::raw_exchange(port, big_body).rfind("HTTP/1.1 413", 0), 0U);
  EXPECT_EQ(testing::raw_exchange(port, "GARBAGE\r\n\r\n").rfind("HTTP/1.1 400", 0), 0U);
  // Half a request, then silence: 408 after the request timeout, and the socket closes.
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(testing::raw_exchange(port, "GET /healthz HTTP/1.1\r\nHost:").rfind("HTTP/1.1 408", 0),
            0U);
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(15));
  // A connection that sends nothing is closed without an answer.
  EXPECT_EQ(testing::raw_exchange(port, ""), "");
  // Two requests on one kept-alive connection.
  const std::string two =
      testing::raw_exchange(port,
                            "GET /healthz HTTP/1.1\r\nHost: x\r\n\r\nGET /healthz "
                            "HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n");
  EXPECT_EQ(std::count(two.begin(), two.end(), 'H') >= 2, true);
  EXPECT_NE(two.find("ok\n"), two.rfind("ok\n"));
  EXPECT_EQ(testing::http_get(port, "/healthz").status, 200);
}

TEST(HttpServer, TheTokenGuardsTheApiAndTheStream) {
  auto log = std::make_shared<FakeLog>();
  ServerOptions options = http_options(log);
  options.token = "s3cret";
  ServerHarness h(options);
  ASSERT_TRUE(h.ok()) << h.error();
  const int port = h.server().http_port();
  EXPECT_EQ(testing::http_get(port, "/healthz").status, 200);
  EXPECT_EQ(testing::http_get(port, "/api/v1/sessions").status, 401);
  EXPECT_EQ(
      testing::http_get(port, "/api/v1/sessions", {{"Authorization", "Bearer s3cret"}}).status,
      200);
  const std::string id = [&] {
    grpc::ClientContext context;
    context.AddMetadata("authorization", "Bearer s3cret");
    v1::PutMapRequest put;
    *put.mutable_map() = testing::room_map("room");
    v1::PutMapResponse put_response;
    EXPECT_TRUE(h.maps().PutMap(&context, put, &put_response).ok());
    grpc::ClientContext create_context;
    create_context.AddMetadata("authorization", "Bearer s3cret");
    v1::CreateSessionRequest create;
    create.set_map_name("room");
    v1::CreateSessionResponse response;
    EXPECT_TRUE(h.sessions().CreateSession(&create_context, create, &response).ok());
    return response.session().id();
  }();
  testing::StreamClient refused(port, id);
  EXPECT_FALSE(refused.connected());
  // The refusal itself (a WebSocket client does not show the status of a declined upgrade).
  const auto upgrade_status = [&](std::initializer_list<std::pair<std::string, std::string>>
                                      extra) {
    std::vector<std::pair<std::string, std::string>> headers = {
        {"Connection", "Upgrade"},
        {"Upgrade", "websocket"},
        {"Sec-WebSocket-Version", "13"},
        {"Sec-WebSocket-Key", "dGhlIHNhbXBsZSBub25jZQ=="}};
    headers.insert(headers.end(), extra.begin(), extra.end());
    testing::HttpReply reply;
    boost::asio::io_context io;
    boost::beast::tcp_stream stream(io);
    stream.expires_after(std::chrono::seconds(20));
    stream.connect({boost::asio::ip::make_address("127.0.0.1"), static_cast<unsigned short>(port)});
    testing::http::request<testing::http::empty_body> request{
        testing::http::verb::get, "/api/v1/sessions/" + id + "/stream", 11};
    request.set(testing::http::field::host, "127.0.0.1:" + std::to_string(port));
    for (const auto& [name, value] : headers) request.set(name, value);
    testing::http::write(stream, request);
    boost::beast::flat_buffer buffer;
    testing::http::response<testing::http::string_body> response;
    testing::http::read(stream, buffer, response);
    return static_cast<int>(response.result_int());
  };
  EXPECT_EQ(upgrade_status({}), 401);
  testing::StreamClient allowed(port, id, {{"Authorization", "Bearer s3cret"}});
  EXPECT_TRUE(allowed.connected());
  // The login form's cookie opens the page and the stream from the same origin only.
  const testing::HttpReply login =
      testing::http_request(port, testing::http::verb::post, "/login", "token=s3cret");
  ASSERT_EQ(login.status, 303);
  const std::string cookie =
      login.header(testing::http::field::set_cookie)
          .substr(0, login.header(testing::http::field::set_cookie).find(';'));
  EXPECT_EQ(testing::http_get(port, "/", {{"Cookie", cookie}}).status, 200);
  testing::StreamClient with_cookie(port, id, {{"Cookie", cookie}});
  EXPECT_TRUE(with_cookie.connected());
  testing::StreamClient cross_site(port, id,
                                   {{"Cookie", cookie}, {"Origin", "http://evil.example"}});
  EXPECT_FALSE(cross_site.connected());
  EXPECT_EQ(upgrade_status({{"Cookie", cookie}, {"Origin", "http://evil.example"}}), 403);
}

TEST(HttpServer, ServesHttpsWithTheServersCertificate) {
  if (std::system("openssl version > /dev/null 2>&1") != 0) {
    GTEST_SKIP() << "the openssl command line tool is not installed";
  }
  const auto dir = testing::make_temp_dir("http-tls");
  ASSERT_EQ(std::system(("openssl req -x509 -newkey rsa:2048 -nodes -days 1 -subj /CN=localhost "
                         "-keyout " +
                         (dir / "key.pem").string() + " -out " + (dir / "cert.pem").string() +
                         " > /dev/null 2>&1")
                            .c_str()),
            0);
  auto log = std::make_shared<FakeLog>();
  ServerOptions options = http_options(log);
  options.tls_cert_file = dir / "cert.pem";
  options.tls_key_file = dir / "key.pem";
  ServerHarness h(options);
  ASSERT_TRUE(h.ok()) << h.error();
  const int port = h.server().http_port();

  boost::asio::io_context io;
  boost::asio::ssl::context tls(boost::asio::ssl::context::tls_client);
  tls.set_verify_mode(boost::asio::ssl::verify_none);  // self-signed for the test
  boost::beast::ssl_stream<boost::beast::tcp_stream> stream(io, tls);
  boost::beast::get_lowest_layer(stream).expires_after(std::chrono::seconds(20));
  boost::beast::get_lowest_layer(stream).connect(
      {boost::asio::ip::make_address("127.0.0.1"), static_cast<unsigned short>(port)});
  stream.handshake(boost::asio::ssl::stream_base::client);
  testing::http::request<testing::http::string_body> request{testing::http::verb::get, "/healthz",
                                                             11};
  request.set(testing::http::field::host, "localhost");
  testing::http::write(stream, request);
  boost::beast::flat_buffer buffer;
  testing::http::response<testing::http::string_body> response;
  testing::http::read(stream, buffer, response);
  EXPECT_EQ(response.result_int(), 200U);
  EXPECT_EQ(response.body(), "ok\n");
  // Plain HTTP on the TLS port gets no HTTP answer.
  EXPECT_EQ(testing::raw_exchange(port, "GET /healthz HTTP/1.1\r\nHost: x\r\n\r\n").find("200"),
            std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(HttpServer, ABadHttpAddressOrABusyPortIsAStartError) {
  auto log = std::make_shared<FakeLog>();
  ServerHarness first(http_options(log));
  ASSERT_TRUE(first.ok()) << first.error();
  ServerOptions busy = http_options(log);
  busy.http.listen = "127.0.0.1:" + std::to_string(first.server().http_port());
  PsolocServer second;
  busy.listen = "127.0.0.1:0";
  Result<int> started = second.start(busy);
  ASSERT_FALSE(started.ok());
  EXPECT_NE(started.error().find("cannot listen on " + busy.http.listen), std::string::npos)
      << started.error();
  ServerOptions bad = http_options(log);
  bad.listen = "127.0.0.1:0";
  bad.http.listen = "127.0.0.1:99999";
  PsolocServer third;
  Result<int> refused = third.start(bad);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().find("out of range"), std::string::npos) << refused.error();
}

}  // namespace
}  // namespace psoloc
