#pragma once

// PsolocServer: the whole gRPC server (MapService, SessionService, health and
// reflection) in one object, so tests run it in-process on port 0 and main.cc only
// parses flags and waits for a signal.

#include <atomic>
#include <boost/asio/thread_pool.hpp>
#include <memory>
#include <mutex>
#include <string>

#include <grpcpp/grpcpp.h>

#include "core/common/result.h"
#include "server/handlers/stream_registry.h"
#include "server/server_options.h"

namespace psoloc {

class HttpServer;
class MapStore;
class PreparedMapCache;
class ServerMetrics;
class SessionFeed;
class SessionManager;
class MapServiceImpl;
class SessionServiceImpl;
struct ServiceContext;

class PsolocServer {
 public:
  PsolocServer();
  ~PsolocServer();  // shuts down if still running
  PsolocServer(const PsolocServer&) = delete;
  PsolocServer& operator=(const PsolocServer&) = delete;

  // Loads the maps, binds and starts serving. Returns the bound port (the chosen
  // one when options.listen asks for port 0).
  Result<int> start(const ServerOptions& options);
  // Stops accepting calls, finishes every Localize stream with CANCELLED, gives
  // in-flight calls options.shutdown_deadline_s, then drains the worker pool and
  // releases every session. Idempotent.
  void shutdown();

  int port() const { return port_; }
  // options.listen with the bound port, e.g. "127.0.0.1:50051".
  const std::string& address() const { return address_; }
  // The HTTP port (options.http.listen with the bound port), or 0 / "" without --http.
  int http_port() const;
  std::string http_address() const;
  // Serving gRPC and not shutting down (GET /readyz).
  bool ready() const { return ready_.load(); }

  // True on one of the worker pool's threads (tests check no compute runs on a
  // gRPC thread).
  bool on_worker_pool() const;

  // For tests and main: the running server's parts (null before start).
  MapStore* maps() { return maps_.get(); }
  PreparedMapCache* prepared_maps() { return prepared_maps_.get(); }
  SessionManager* sessions() { return sessions_.get(); }

 private:
  ServerOptions options_;
  std::unique_ptr<boost::asio::thread_pool> pool_;
  std::unique_ptr<MapStore> maps_;
  std::unique_ptr<PreparedMapCache> prepared_maps_;  // sessions hold what it gives out
  // With --http: the metrics and the sessions' taps (declared before sessions_, so
  // they outlive every session), and the HTTP port.
  std::unique_ptr<ServerMetrics> metrics_;
  std::shared_ptr<SessionFeed> feed_;
  std::unique_ptr<SessionManager> sessions_;
  std::unique_ptr<HttpServer> http_;
  StreamRegistry streams_;
  std::unique_ptr<ServiceContext> ctx_;
  std::unique_ptr<MapServiceImpl> map_service_;
  std::unique_ptr<SessionServiceImpl> session_service_;
  std::unique_ptr<grpc::Server> server_;
  std::mutex lifecycle_mutex_;
  bool running_ = false;
  std::atomic<bool> ready_{false};
  int port_ = 0;
  std::string address_;
};

}  // namespace psoloc
