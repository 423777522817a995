#pragma once

// HttpContext: what every HTTP connection and viewer may use. Owned by HttpServer,
// which outlives them all.

#include <boost/asio/ssl/context.hpp>

#include "server/http/connection_registry.h"
#include "server/http/http_options.h"
#include "server/http/router.h"

namespace psoloc {

class ServerMetrics;

struct HttpContext {
  HttpOptions options;
  Router& router;
  ServerMetrics& metrics;
  ConnectionRegistry& registry;
  boost::asio::ssl::context* tls = nullptr;  // null: plain HTTP
};

}  // namespace psoloc
