#include "server/http/router.h"

#include <gtest/gtest.h>

#include <boost/asio/thread_pool.hpp>

#include "server/http/server_metrics.h"
#include "server/http/session_feed.h"
#include "server/session/session_manager.h"
#include "server/storage/map_store.h"
#include "tests/server/server_test_support.h"

namespace psoloc {
namespace {

namespace http = boost::beast::http;

class RouterTest : public ::testing::Test {
 protected:
  explicit RouterTest(std::string token = "") : auth_(std::move(token)) {
    EXPECT_TRUE(maps_->put(testing::room_map("room")).ok());
    EXPECT_TRUE(maps_->put(testing::grid_map("grid")).ok());
  }
  ~RouterTest() override {
    sessions_.stop(grpc::Status(grpc::StatusCode::CANCELLED, "test over"));
    pool_.join();
  }

  std::string open_session(const std::string& map) {
    EXPECT_TRUE(sessions_.reserve(map).ok());
    auto session = sessions_.commit(map, LocalizerConfig{},
                                    std::make_unique<testing::FakeLocalizer>(log_, nullptr));
    return session->id();
  }
  HttpResponse get(const std::string& target,
                   std::initializer_list<std::pair<http::field, std::string>> headers = {},
                   http::verb verb = http::verb::get, const std::string& body = {}) {
    HttpRequest request{verb, target, 11};
    for (const auto& [field, value] : headers) request.set(field, value);
    request.body() = body;
    request.prepare_payload();
    return router_.handle(request);
  }

  boost::asio::thread_pool pool_{1};
  std::shared_ptr<testing::FakeLog> log_ = std::make_shared<testing::FakeLog>();
  ServerMetrics metrics_{"1.2.3", "abc"};
  std::shared_ptr<SessionFeed> feed_ = std::make_shared<SessionFeed>(&metrics_);
  std::unique_ptr<MapStore> maps_ = std::move(MapStore::open("")).value();
  SessionManager sessions_{pool_.get_executor(), SessionManagerOptions{8, 0.0, feed_}};
  HttpAuth auth_;
  bool ready_ = true;
  Router router_{
      RouterContext{*maps_, sessions_, *feed_, metrics_, auth_, [this] { return ready_; }, false}};
};

TEST_F(RouterTest, ServesProbesPageAndApi) {
  EXPECT_EQ(get("/healthz").body(), "ok\n");
  EXPECT_EQ(get("/readyz").result(), http::status::ok);
  ready_ = false;
  EXPECT_EQ(get("/readyz").result(), http::status::service_unavailable);
  ready_ = true;

  const HttpResponse page = get("/");
  EXPECT_EQ(page.result(), http::status::ok);
  EXPECT_NE(page.body().find("<canvas"), std::string::npos);
  EXPECT_NE(std::string(page[http::field::content_type]).find("text/html"), std::string::npos);
  EXPECT_NE(std::string(page["Content-Security-Policy"]).find("default-src 'none'"),
            std::string::npos);

  const std::string id = open_session("room");
  const HttpResponse maps = get("/api/v1/maps");
  EXPECT_EQ(maps.result(), http::status::ok);
  EXPECT_EQ(maps.body(),
            R"({"maps":[{"name":"grid","kind":"grid","walls":0,"width":3,"height":4,)"
            R"("resolution":0.05,"sessions":0},{"name":"room","kind":"walls","walls":4,)"
            R"("width":0,"height":0,"resolution":0,"sessions":1}]})");
  EXPECT_NE(get("/api/v1/maps/room").body().find(R"("polygons":[[0,0,4,0,4,3,0,3]])"),
            std::string::npos);
  EXPECT_NE(get("/api/v1/maps/grid").body().find(R"("png":")"), std::string::npos);
  const HttpResponse sessions = get("/api/v1/sessions");
  EXPECT_NE(sessions.body().find(R"("id":")" + id + R"(","map":"room","state":"open")"),
            std::string::npos)
      << sessions.body();
  EXPECT_NE(get("/api/v1/sessions/" + id).body().find(R"("trail":[])"), std::string::npos);
  EXPECT_EQ(get("/api/v1/sessions/" + id + "/stream").result(), http::status::upgrade_required);
}

TEST_F(RouterTest, AnswersBadRequestsWithPreciseCodes) {
  const std::pair<std::string, http::status> cases[] = {
      {"/nope", http::status::not_found},
      {"/api/v1/maps/nope", http::status::not_found},
      {"/api/v1/maps/..%2fetc", http::status::bad_request},
      {"/api/v1/maps/a%20b", http::status::bad_request},
      {"/api/v1/sessions/xyz", http::status::bad_request},
      {"/api/v1/sessions/" + std::string(32, 'a'), http::status::not_found},
      {"/a/../b", http::status::bad_request},
      {"//", http::status::bad_request},
  };
  for (const auto& [target, status] : cases) {
    const HttpResponse response = get(target);
    EXPECT_EQ(response.result(), status) << target;
    EXPECT_EQ(response.body().rfind("{\"error\":", 0), 0U) << target << ": " << response.body();
  }
  EXPECT_EQ(get("/api/v1/maps", {}, http::verb::post).result(), http::status::method_not_allowed);
  EXPECT_EQ(get("/api/v1/maps", {}, http::verb::delete_).result(),
            http::status::method_not_allowed);
  // HEAD: GET's headers, no body.
  const HttpResponse head = get("/api/v1/maps", {}, http::verb::head);
  EXPECT_EQ(head.result(), http::status::ok);
  EXPECT_TRUE(head.body().empty());
  EXPECT_NE(std::string(head[http::field::content_length]), "0");
}

TEST_F(RouterTest, MetricsAreTheTextExposition) {
  open_session("room");
  const HttpResponse metrics = get("/metrics");
  EXPECT_EQ(metrics.result(), http::status::ok);
  EXPECT_NE(std::string(metrics[http::field::content_type]).find("version=0.0.4"),
            std::string::npos);
  for (const char* line :
       {"psoloc_sessions{state=\"open\"} 1\n", "psoloc_sessions{state=\"streaming\"} 0\n",
        "psoloc_maps 2\n", "psoloc_build_info{version=\"1.2.3\",commit=\"abc\"} 1\n",
        "psoloc_estimates_total{status=\"LOCALIZED\"} 0\n"}) {
    EXPECT_NE(metrics.body().find(line), std::string::npos) << line;
  }
}

TEST_F(RouterTest, StreamsAreAuthorizedForOpenSessionsOnly) {
  const std::string id = open_session("room");
  HttpRequest request{http::verb::get, "/api/v1/sessions/" + id + "/stream", 11};
  request.set(http::field::host, "127.0.0.1:1");
  EXPECT_TRUE(
      std::holds_alternative<std::shared_ptr<LiveSession>>(router_.authorize_stream(request)));
  request.set(http::field::origin, "http://evil.example");
  auto refused = router_.authorize_stream(request);
  ASSERT_TRUE(std::holds_alternative<HttpResponse>(refused));
  EXPECT_EQ(std::get<HttpResponse>(refused).result(), http::status::forbidden);
  request.set(http::field::origin, "http://127.0.0.1:1");
  EXPECT_TRUE(
      std::holds_alternative<std::shared_ptr<LiveSession>>(router_.authorize_stream(request)));
  sessions_.close(id, grpc::Status::OK);
  auto gone = router_.authorize_stream(request);
  ASSERT_TRUE(std::holds_alternative<HttpResponse>(gone));
  EXPECT_EQ(std::get<HttpResponse>(gone).result(), http::status::not_found);
}

class TokenRouterTest : public RouterTest {
 protected:
  TokenRouterTest() : RouterTest("s3cret") {}
};

TEST_F(TokenRouterTest, EverythingButProbesNeedsTheTokenOrTheLoginCookie) {
  EXPECT_EQ(get("/healthz").result(), http::status::ok);
  EXPECT_EQ(get("/readyz").result(), http::status::ok);
  const HttpResponse page = get("/");
  EXPECT_EQ(page.result(), http::status::see_other);
  EXPECT_EQ(std::string(page[http::field::location]), "/login");
  const HttpResponse api = get("/api/v1/maps");
  EXPECT_EQ(api.result(), http::status::unauthorized);
  EXPECT_EQ(std::string(api[http::field::www_authenticate]), "Bearer");
  EXPECT_EQ(get("/metrics").result(), http::status::unauthorized);
  EXPECT_EQ(get("/metrics", {{http::field::authorization, "Bearer wrong"}}).result(),
            http::status::unauthorized);
  EXPECT_EQ(get("/metrics", {{http::field::authorization, "Bearer s3cret"}}).result(),
            http::status::ok);

  EXPECT_NE(get("/login").body().find("<form"), std::string::npos);
  const HttpResponse failed = get("/login", {}, http::verb::post, "token=nope");
  EXPECT_EQ(failed.result(), http::status::see_other);
  EXPECT_EQ(std::string(failed[http::field::location]), "/login?failed=1");
  EXPECT_TRUE(std::string(failed[http::field::set_cookie]).empty());

  const HttpResponse login = get("/login", {}, http::verb::post, "token=s3cret");
  EXPECT_EQ(login.result(), http::status::see_other);
  const std::string cookie = std::string(login[http::field::set_cookie]);
  EXPECT_NE(cookie.find("HttpOnly"), std::string::npos);
  EXPECT_NE(cookie.find("SameSite=Strict"), std::string::npos);
  const std::string value = cookie.substr(0, cookie.find(';'));
  EXPECT_EQ(get("/", {{http::field::cookie, value}}).result(), http::status::ok);
  EXPECT_EQ(get("/api/v1/sessions", {{http::field::cookie, value}}).result(), http::status::ok);
}

}  // namespace
}  // namespace psoloc
