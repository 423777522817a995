#pragma once

// Router: what the HTTP port answers, one request at a time, with no network in
// sight (the connections do the I/O; the fuzz target and the unit tests call this
// directly). Routes:
//   GET /healthz, /readyz                 liveness and readiness, never behind the token
//   GET /                                 the operator's page (else to /login)
//   GET, POST /login                      the login form; POST sets the login cookie
//   GET /metrics                          Prometheus text exposition
//   GET /api/v1/maps, /api/v1/maps/{name}, /api/v1/sessions, /api/v1/sessions/{id}
//   GET /api/v1/sessions/{id}/stream      WebSocket upgrade only (authorize_stream)
// HEAD is answered wherever GET is. Errors are JSON {"error": ...} with a precise code.

#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <variant>

#include <boost/beast/http/message.hpp>
#include <boost/beast/http/string_body.hpp>

#include "server/http/api_json.h"
#include "server/http/http_auth.h"

namespace psoloc {

class MapStore;
class SessionManager;
class SessionFeed;
class ServerMetrics;

using HttpRequest = boost::beast::http::request<boost::beast::http::string_body>;
using HttpResponse = boost::beast::http::response<boost::beast::http::string_body>;

struct RouterContext {
  MapStore& maps;
  SessionManager& sessions;
  SessionFeed& feed;
  ServerMetrics& metrics;
  HttpAuth& auth;
  std::function<bool()> ready;  // the gRPC port serves and the server is not stopping
  bool secure = false;          // the port speaks TLS (cookies get Secure)
};

class Router {
 public:
  explicit Router(RouterContext context) : ctx_(std::move(context)) {}

  // Any request that is not a WebSocket upgrade.
  HttpResponse handle(const HttpRequest& request);
  // An upgrade to /api/v1/sessions/{id}/stream: the session to stream, or the
  // refusal (401, 403 cross-origin, 404, 400).
  std::variant<std::shared_ptr<LiveSession>, HttpResponse> authorize_stream(
      const HttpRequest& request);

 private:
  HttpResponse route(const HttpRequest& request);
  std::vector<SessionSummary> summaries();
  std::optional<SessionSummary> summary(const std::string& id);
  HttpResponse map_response(const HttpRequest& request, const std::string& name);

  RouterContext ctx_;
  std::mutex cache_mutex_;
  // Map name -> (the stored map it was made from, its JSON): a grid's PNG is encoded
  // once per version of the map, not per request.
  std::map<std::string, std::pair<std::weak_ptr<const v1::Map>, std::shared_ptr<const std::string>>>
      map_cache_;
};

// A response with the headers every answer carries (no caching, no sniffing, no framing).
HttpResponse make_response(const HttpRequest& request, boost::beast::http::status status,
                           std::string content_type, std::string body);

}  // namespace psoloc
