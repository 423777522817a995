#include "server/http/router.h"

#include <boost/beast/http/field.hpp>
#include <boost/beast/http/verb.hpp>

#include <spdlog/spdlog.h>

#include "server/http/metrics_writer.h"
#include "server/http/request_target.h"
#include "server/http/server_metrics.h"
#include "server/http/session_feed.h"
#include "server/http/static_page.h"
#include "server/session/session_id.h"
#include "server/session/session_manager.h"
#include "server/storage/map_name.h"
#include "server/storage/map_store.h"
#include "wire/map_convert.h"

namespace psoloc {

namespace http = boost::beast::http;

namespace {

// Boost 1.74's Beast has its own string_view.
std::string_view view(boost::beast::string_view s) { return {s.data(), s.size()}; }

constexpr const char* kJson = "application/json";
constexpr const char* kHtml = "text/html; charset=utf-8";
constexpr const char* kText = "text/plain; charset=utf-8";

HttpResponse json_error(const HttpRequest& request, http::status status,
                        const std::string& message) {
  return make_response(request, status, kJson, error_document(message));
}

HttpResponse redirect(const HttpRequest& request, const std::string& location) {
  HttpResponse response = make_response(request, http::status::see_other, kText, "");
  response.set(http::field::location, location);
  return response;
}

HttpResponse method_not_allowed(const HttpRequest& request, const char* allowed) {
  HttpResponse response =
      json_error(request, http::status::method_not_allowed,
                 std::string(request.method_string()) + " is not allowed here; use " + allowed);
  response.set(http::field::allow, allowed);
  return response;
}

bool is_get(const HttpRequest& request) {
  return request.method() == http::verb::get || request.method() == http::verb::head;
}

// Same-origin check for the stream: a page on another site must not open a stream with
// the operator's login cookie. Clients that send no Origin (scripts) are not browsers.
bool same_origin(const HttpRequest& request) {
  const auto origin = request.find(http::field::origin);
  if (origin == request.end()) return true;
  const auto host = request.find(http::field::host);
  if (host == request.end()) return false;
  const std::string_view o = view(origin->value());
  const size_t scheme_end = o.find("://");
  if (scheme_end == std::string_view::npos) return false;
  return o.substr(scheme_end + 3) == view(host->value());
}

}  // namespace

HttpResponse make_response(const HttpRequest& request, http::status status,
                           std::string content_type, std::string body) {
  HttpResponse response{status, request.version()};
  response.set(http::field::server, "psoloc-server");
  response.set(http::field::content_type, std::move(content_type));
  response.set(http::field::cache_control, "no-store");
  response.set("X-Content-Type-Options", "nosniff");
  response.set("X-Frame-Options", "DENY");
  response.set("Referrer-Policy", "no-referrer");
  response.keep_alive(request.keep_alive());
  response.body() = std::move(body);
  response.prepare_payload();
  return response;
}

HttpResponse Router::handle(const HttpRequest& request) {
  HttpResponse response;
  try {
    response = route(request);
  } catch (const std::exception& e) {
    // Nothing here should throw; if it does, the connection gets a 500, not the server.
    spdlog::error("http: {} {} failed: {}", std::string(request.method_string()),
                  std::string(request.target()), e.what());
    response = json_error(request, http::status::internal_server_error,
                          std::string("internal error: ") + e.what());
  }
  if (request.method() == http::verb::head) {
    const std::string length = std::to_string(response.body().size());
    response.body().clear();
    response.set(http::field::content_length, length);
  }
  ctx_.metrics.count_http_request(static_cast<int>(response.result_int()));
  return response;
}

HttpResponse Router::route(const HttpRequest& request) {
  Result<RequestTarget> target = parse_request_target(view(request.target()));
  if (!target.ok()) return json_error(request, http::status::bad_request, target.error());
  const std::vector<std::string>& path = target->segments;
  const auto starts = [&](std::initializer_list<const char*> prefix) {
    if (path.size() < prefix.size()) return false;
    size_t i = 0;
    for (const char* p : prefix) {
      if (path[i++] != p) return false;
    }
    return true;
  };

  // Probes answer without the token, like gRPC health checks.
  if (path.size() == 1 && (path[0] == "healthz" || path[0] == "readyz")) {
    if (!is_get(request)) return method_not_allowed(request, "GET, HEAD");
    if (path[0] == "healthz") return make_response(request, http::status::ok, kText, "ok\n");
    return ctx_.ready() ? make_response(request, http::status::ok, kText, "ready\n")
                        : make_response(request, http::status::service_unavailable, kText,
                                        "not ready: starting or shutting down\n");
  }
  if (path.size() == 1 && path[0] == "favicon.ico") {  // browsers ask; there is none
    return make_response(request, http::status::no_content, kText, "");
  }
  if (path.size() == 1 && path[0] == "login") {
    if (!ctx_.auth.enabled()) return redirect(request, "/");
    if (is_get(request))
      return make_response(request, http::status::ok, kHtml, std::string(login_page()));
    if (request.method() != http::verb::post) return method_not_allowed(request, "GET, HEAD, POST");
    std::optional<std::string> login = ctx_.auth.login(form_value(request.body(), "token"));
    if (!login.has_value()) return redirect(request, "/login?failed=1");
    HttpResponse response = redirect(request, "/");
    response.set(http::field::set_cookie,
                 std::string(HttpAuth::kCookieName) + "=" + *login +
                     "; Path=/; HttpOnly; SameSite=Strict; Max-Age=" +
                     std::to_string(std::chrono::seconds(HttpAuth::kLoginLifetime).count()) +
                     (ctx_.secure ? "; Secure" : ""));
    return response;
  }

  const HttpAuth::Verdict verdict = ctx_.auth.check(view(request[http::field::authorization]),
                                                    view(request[http::field::cookie]));
  if (verdict != HttpAuth::Verdict::kAllowed) {
    if (path.empty() && is_get(request)) return redirect(request, "/login");
    HttpResponse response =
        json_error(request, http::status::unauthorized,
                   verdict == HttpAuth::Verdict::kMissing
                       ? "missing 'Authorization: Bearer <token>' header (or log in at /login)"
                       : "invalid bearer token or login");
    response.set(http::field::www_authenticate, "Bearer");
    return response;
  }

  if (!is_get(request)) return method_not_allowed(request, "GET, HEAD");
  if (path.empty()) {
    HttpResponse response =
        make_response(request, http::status::ok, kHtml, std::string(index_page()));
    // The page is one file: its own inline script and style, nothing from elsewhere.
    response.set("Content-Security-Policy",
                 "default-src 'none'; script-src 'unsafe-inline'; style-src 'unsafe-inline'; "
                 "img-src data:; connect-src 'self'; form-action 'self'; frame-ancestors 'none'");
    return response;
  }
  if (path.size() == 1 && path[0] == "metrics") {
    ctx_.metrics.update_state_gauges(ctx_.sessions, ctx_.maps);
    return make_response(request, http::status::ok, kPrometheusContentType,
                         write_prometheus_text(ctx_.metrics.registry().snapshot()));
  }
  if (starts({"api", "v1", "maps"})) {
    if (path.size() == 3) {
      return make_response(request, http::status::ok, kJson,
                           maps_document(ctx_.maps.list(), summaries()));
    }
    if (path.size() == 4) return map_response(request, path[3]);
  }
  if (starts({"api", "v1", "sessions"})) {
    if (path.size() == 3) {
      return make_response(request, http::status::ok, kJson, sessions_document(summaries()));
    }
    if (path.size() == 4 || (path.size() == 5 && path[4] == "stream")) {
      if (Status s = validate_session_id(path[3]); !s.ok()) {
        return json_error(request, http::status::bad_request, s.error());
      }
      std::optional<SessionSummary> s = summary(path[3]);
      if (!s.has_value()) {
        return json_error(request, http::status::not_found, "no session " + path[3]);
      }
      if (path.size() == 5) {
        HttpResponse response = json_error(request, http::status::upgrade_required,
                                           "the stream is a WebSocket: send an upgrade request");
        response.set(http::field::upgrade, "websocket");
        return response;
      }
      std::shared_ptr<LiveSession> live = ctx_.feed.find(path[3]);
      return make_response(
          request, http::status::ok, kJson,
          session_document(*s, live != nullptr ? live->trail() : std::vector<Pose2>{}));
    }
  }
  return json_error(request, http::status::not_found,
                    "no such resource: " + std::string(request.target().substr(0, 200)));
}

std::variant<std::shared_ptr<LiveSession>, HttpResponse> Router::authorize_stream(
    const HttpRequest& request) {
  Result<RequestTarget> target = parse_request_target(view(request.target()));
  if (!target.ok()) return json_error(request, http::status::bad_request, target.error());
  const std::vector<std::string>& path = target->segments;
  if (path.size() != 5 || path[0] != "api" || path[1] != "v1" || path[2] != "sessions" ||
      path[4] != "stream") {
    return json_error(request, http::status::not_found,
                      "WebSocket upgrades are served only at /api/v1/sessions/{id}/stream");
  }
  const HttpAuth::Verdict verdict = ctx_.auth.check(view(request[http::field::authorization]),
                                                    view(request[http::field::cookie]));
  if (verdict != HttpAuth::Verdict::kAllowed) {
    return json_error(request, http::status::unauthorized, "missing or invalid token or login");
  }
  if (!same_origin(request)) {
    return json_error(request, http::status::forbidden,
                      "cross-origin stream refused: Origin does not match Host");
  }
  if (Status s = validate_session_id(path[3]); !s.ok()) {
    return json_error(request, http::status::bad_request, s.error());
  }
  std::shared_ptr<LiveSession> live = ctx_.feed.find(path[3]);
  if (live == nullptr || ctx_.sessions.get(path[3]) == nullptr) {
    return json_error(request, http::status::not_found, "no session " + path[3]);
  }
  return live;
}

std::vector<SessionSummary> Router::summaries() {
  std::vector<SessionSummary> out;
  for (const std::shared_ptr<Session>& session : ctx_.sessions.list()) {
    SessionSummary s{
        session->id(), session->map_name(), session->attached(), session->idle_seconds(), {},
        std::nullopt};
    if (std::shared_ptr<LiveSession> live = ctx_.feed.find(session->id())) {
      s.stats = live->stats();
      s.latest = live->latest();
    }
    out.push_back(std::move(s));
  }
  return out;
}

std::optional<SessionSummary> Router::summary(const std::string& id) {
  std::shared_ptr<Session> session = ctx_.sessions.get(id);
  if (session == nullptr) return std::nullopt;
  SessionSummary s{
      session->id(), session->map_name(), session->attached(), session->idle_seconds(), {},
      std::nullopt};
  if (std::shared_ptr<LiveSession> live = ctx_.feed.find(id)) {
    s.stats = live->stats();
    s.latest = live->latest();
  }
  return s;
}

HttpResponse Router::map_response(const HttpRequest& request, const std::string& name) {
  if (Status s = validate_map_name(name); !s.ok()) {
    return json_error(request, http::status::bad_request, s.error());
  }
  std::shared_ptr<const v1::Map> stored = ctx_.maps.get(name);
  if (stored == nullptr)
    return json_error(request, http::status::not_found, "no map named '" + name + "'");
  {
    std::lock_guard<std::mutex> lock(cache_mutex_);
    auto it = map_cache_.find(name);
    if (it != map_cache_.end() && it->second.first.lock() == stored) {
      return make_response(request, http::status::ok, kJson, *it->second.second);
    }
  }
  Result<Map> map = from_proto(*stored);
  if (!map.ok()) {
    return json_error(request, http::status::internal_server_error,
                      "stored map '" + name + "' does not convert: " + map.error());
  }
  auto json = std::make_shared<const std::string>(map_document(name, *map));
  {
    std::lock_guard<std::mutex> lock(cache_mutex_);
    std::erase_if(map_cache_, [](const auto& entry) { return entry.second.first.expired(); });
    map_cache_[name] = {stored, json};
  }
  return make_response(request, http::status::ok, kJson, *json);
}

}  // namespace psoloc
