#pragma once

// HttpServer: psoloc-server's --http port on its own I/O thread (so a page, a scrape
// or a slow viewer never takes a localization worker): the listener, the router and
// every connection and viewer. Started and stopped by PsolocServer.

#include <boost/asio/io_context.hpp>
#include <boost/asio/ssl/context.hpp>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>

#include "core/common/result.h"
#include "server/http/connection_registry.h"
#include "server/http/http_auth.h"
#include "server/http/http_context.h"
#include "server/http/http_options.h"
#include "server/http/router.h"

namespace psoloc {

class HttpListener;

// What the HTTP port serves from, besides its options.
struct HttpServerParts {
  MapStore& maps;
  SessionManager& sessions;
  SessionFeed& feed;
  ServerMetrics& metrics;
  std::function<bool()> ready;
  std::string token;                    // empty: no auth
  std::filesystem::path tls_cert_file;  // with tls_key_file: HTTPS
  std::filesystem::path tls_key_file;
};

class HttpServer {
 public:
  static Result<std::unique_ptr<HttpServer>> start(const HttpOptions& options,
                                                   HttpServerParts parts);
  ~HttpServer();  // stop()
  HttpServer(const HttpServer&) = delete;
  HttpServer& operator=(const HttpServer&) = delete;

  int port() const { return port_; }
  // options.listen with the bound port, e.g. "127.0.0.1:8080".
  const std::string& address() const { return address_; }
  bool tls() const { return tls_ != nullptr; }
  // Closes the port, every connection and viewer, and joins the thread. Idempotent.
  void stop();

 private:
  HttpServer(const HttpOptions& options, HttpServerParts parts);

  HttpOptions options_;
  HttpAuth auth_;
  std::unique_ptr<boost::asio::ssl::context> tls_;
  Router router_;
  ConnectionRegistry registry_;
  HttpContext ctx_;
  boost::asio::io_context io_;
  std::shared_ptr<HttpListener> listener_;
  std::thread thread_;
  int port_ = 0;
  std::string address_;
  bool running_ = false;
};

}  // namespace psoloc
