// Fuzzes the HTTP port's request path on untrusted bytes, as a connection runs it:
// Beast's request parser under the port's limits (HttpOptions), then the Router (a
// stream upgrade through authorize_stream), against a small server state with a
// token, a map and a session. Promises checked: never crash or throw; every answer
// has a valid status and a Content-Length equal to its body (HEAD: empty body);
// errors are JSON; nothing but /healthz, /readyz, /favicon.ico and /login is
// answered 2xx without the token.

#include <boost/asio/thread_pool.hpp>
#include <boost/beast/http/parser.hpp>
#include <boost/beast/websocket/rfc6455.hpp>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "server/http/http_auth.h"
#include "server/http/http_options.h"
#include "server/http/request_target.h"
#include "server/http/router.h"
#include "server/http/server_metrics.h"
#include "server/http/session_feed.h"
#include "server/session/session_manager.h"
#include "server/storage/map_store.h"
#include "tests/fuzz/fuzz_check.h"

namespace {

namespace http = boost::beast::http;

// The session's localizer is never run here: the router only reads sessions.
class IdleLocalizer : public psoloc::Localizer {
 public:
  psoloc::LocalizationResult process(const psoloc::Scan&, const psoloc::Pose2&) override {
    return {};
  }
  void reset() override {}
};

psoloc::v1::Map room_map() {
  psoloc::v1::Map map;
  map.set_name("room");
  psoloc::v1::Polygon* polygon = map.mutable_walls()->add_polygons();
  for (const auto& [x, y] :
       std::vector<std::pair<double, double>>{{0, 0}, {4, 0}, {4, 3}, {0, 3}}) {
    psoloc::v1::Point2* p = polygon->add_corners();
    p->set_x(x);
    p->set_y(y);
  }
  return map;
}

psoloc::v1::Map grid_map() {
  psoloc::v1::Map map;
  map.set_name("grid");
  psoloc::v1::OccupancyGrid* grid = map.mutable_grid();
  grid->set_width(3);
  grid->set_height(4);
  grid->set_resolution(0.05);
  grid->set_cells(std::string(12, '\0'));
  return map;
}

struct Fixture {
  boost::asio::thread_pool pool{1};
  psoloc::ServerMetrics metrics{"fuzz", "fuzz"};
  std::shared_ptr<psoloc::SessionFeed> feed = std::make_shared<psoloc::SessionFeed>(&metrics);
  std::unique_ptr<psoloc::MapStore> maps = std::move(psoloc::MapStore::open("")).value();
  psoloc::SessionManager sessions{pool.get_executor(), psoloc::SessionManagerOptions{4, 0.0, feed}};
  psoloc::HttpAuth auth{"token"};
  psoloc::Router router{
      psoloc::RouterContext{*maps, sessions, *feed, metrics, auth, [] { return true; }, false}};

  Fixture() {
    (void)maps->put(room_map());
    (void)maps->put(grid_map());
    if (sessions.reserve("room").ok()) {
      sessions.commit("room", psoloc::LocalizerConfig{}, std::make_unique<IdleLocalizer>());
    }
  }
};

void check_response(const psoloc::HttpRequest& request, const psoloc::HttpResponse& response,
                    bool authorized) {
  const unsigned status = response.result_int();
  FUZZ_CHECK(status >= 200 && status < 600, "status " + std::to_string(status));
  const std::string length(response[http::field::content_length]);
  if (request.method() == http::verb::head) {
    FUZZ_CHECK(response.body().empty(), "a HEAD answer has a body");
  } else {
    FUZZ_CHECK(
        length == std::to_string(response.body().size()),
        "Content-Length " + length + " for a body of " + std::to_string(response.body().size()));
  }
  if (status >= 400 && request.method() != http::verb::head) {
    FUZZ_CHECK(response.body().rfind("{\"error\":", 0) == 0, "an error that is not JSON");
  }
  if (!authorized && status >= 200 && status < 300) {
    const std::string target(request.target());
    psoloc::Result<psoloc::RequestTarget> parsed = psoloc::parse_request_target(target);
    const std::string first =
        parsed.ok() && parsed->segments.size() == 1 ? parsed->segments[0] : std::string();
    const bool open =
        first == "healthz" || first == "readyz" || first == "favicon.ico" || first == "login";
    FUZZ_CHECK(open, "answered " + std::to_string(status) + " without the token: " + target);
  }
}

}  // namespace

// NOLINTNEXTLINE(readability-identifier-naming): the name libFuzzer calls.
extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static Fixture* fixture = new Fixture();  // one server state for the whole run
  const psoloc::HttpOptions limits;
  http::request_parser<http::string_body> parser;
  parser.header_limit(limits.max_header_bytes);
  parser.body_limit(limits.max_body_bytes);
  parser.eager(true);
  boost::beast::error_code ec;
  parser.put(boost::asio::buffer(data, size), ec);
  if (ec || !parser.is_done()) return 0;  // the connection answers 400 / 413 / 431 / waits
  const psoloc::HttpRequest request = parser.release();
  const bool authorized =
      fixture->auth.check(std::string_view(request[http::field::authorization].data(),
                                           request[http::field::authorization].size()),
                          std::string_view(request[http::field::cookie].data(),
                                           request[http::field::cookie].size())) ==
      psoloc::HttpAuth::Verdict::kAllowed;
  if (boost::beast::websocket::is_upgrade(request)) {
    auto verdict = fixture->router.authorize_stream(request);
    if (auto* refused = std::get_if<psoloc::HttpResponse>(&verdict)) {
      check_response(request, *refused, authorized);
    } else {
      FUZZ_CHECK(authorized, "a stream opened without the token");
    }
    return 0;
  }
  check_response(request, fixture->router.handle(request), authorized);
  return 0;
}
