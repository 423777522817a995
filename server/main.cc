// psoloc-server: serves MapService and SessionService until SIGINT / SIGTERM.

#include <algorithm>
#include <boost/asio/io_context.hpp>
#include <boost/asio/signal_set.hpp>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <future>
#include <thread>

#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include "psoloc/build_info.h"
#include "server/auth/token_auth.h"
#include "server/psoloc_server.h"

// Only the command-line setup can throw outside the handlers below, and only on a
// programming error (a duplicate option name): that should terminate loudly.
int main(int argc, char** argv) {  // NOLINT(bugprone-exception-escape)
  psoloc::ServerOptions options;
  std::string token_file;
  std::string log_level = "info";
  CLI::App app{"psoloc-server: PSO-ALM global 2D LIDAR localization over gRPC"};
  app.set_version_flag("--version", psoloc::build_info::version_line("psoloc-server"));
  app.add_option("--listen", options.listen, "host:port to listen on (port 0 picks one)")
      ->capture_default_str();
  app.add_option("--http", options.http.listen,
                 "host:port of the operator's HTTP port: web view, JSON API, estimate "
                 "streams, /metrics, /healthz, /readyz (off unless given; port 0 picks one)");
  app.add_option("--data-dir", options.data_dir,
                 "directory of the stored maps (created if missing; empty = memory only)");
  app.add_option("--tls-cert", options.tls_cert_file, "PEM certificate chain (enables TLS)")
      ->check(CLI::ExistingFile);
  app.add_option("--tls-key", options.tls_key_file, "PEM private key")->check(CLI::ExistingFile);
  app.add_option("--token-file", token_file,
                 "file whose first line is the bearer token every call must present")
      ->check(CLI::ExistingFile);
  app.add_option("--max-sessions", options.limits.max_sessions, "open sessions at most")
      ->capture_default_str();
  app.add_option("--idle-timeout", options.idle_timeout_s,
                 "s after which a session with no stream and no scan is closed (0 = never)")
      ->capture_default_str();
  app.add_option("--threads", options.threads, "worker threads (0 = one per core)")
      ->capture_default_str();
  app.add_option("--max-map-cells", options.limits.max_map_cells, "grid cells per map at most")
      ->capture_default_str();
  app.add_option("--max-map-segments", options.limits.max_map_segments,
                 "walls per wall map at most")
      ->capture_default_str();
  app.add_option("--max-beams", options.limits.max_beams_per_scan, "beams per scan at most")
      ->capture_default_str();
  app.add_option("--max-message-bytes", options.limits.max_message_bytes,
                 "largest request accepted, bytes")
      ->capture_default_str();
  app.add_option("--max-population", options.limits.max_population,
                 "largest optimizer.*.population accepted")
      ->capture_default_str();
  app.add_option("--max-iterations", options.limits.max_iterations,
                 "largest optimizer.iterations accepted")
      ->capture_default_str();
  app.add_option("--max-concurrent-localize-once", options.limits.max_concurrent_localize_once,
                 "LocalizeOnce calls computing or queued at once")
      ->capture_default_str();
  app.add_option("--shutdown-deadline", options.shutdown_deadline_s,
                 "s granted to in-flight calls at shutdown")
      ->capture_default_str();
  double shutdown_grace_s = 2.0;
  app.add_option("--shutdown-grace", shutdown_grace_s,
                 "s after the deadline to let running computations end before exiting anyway")
      ->capture_default_str();
  app.add_option("--log-level", log_level, "trace, debug, info, warn, error")
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  spdlog::set_level(spdlog::level::from_str(log_level));
  if (!token_file.empty()) {
    psoloc::Result<std::string> token = psoloc::load_token_file(token_file);
    if (!token.ok()) {
      spdlog::error("{}", token.error());
      return 2;
    }
    options.token = *token;
  }

  // Signals are caught from before the server starts, so an early SIGTERM still
  // shuts down cleanly.
  boost::asio::io_context io;
  boost::asio::signal_set signals(io, SIGINT, SIGTERM);
  int received = 0;
  signals.async_wait([&](const boost::system::error_code& ec, int signal) {
    if (!ec) received = signal;
  });

  psoloc::PsolocServer server;
  psoloc::Result<int> port = server.start(options);
  if (!port.ok()) {
    spdlog::error("psoloc-server: {}", port.error());
    return 1;
  }
  spdlog::info("psoloc-server ready on {}", server.address());
  if (server.http_port() != 0) spdlog::info("psoloc-server http on {}", server.http_address());
  spdlog::info("psoloc-server {} data_dir={} http={}", psoloc::build_info::version_line("version"),
               options.data_dir.empty()
                   ? std::string("none (maps in memory only)")
                   : std::filesystem::absolute(options.data_dir).lexically_normal().string(),
               server.http_port() != 0 ? server.http_address() : std::string("off"));
  spdlog::default_logger()->flush();

  io.run();  // until a signal arrives
  spdlog::info("psoloc-server: received signal {}", received);
  // A computation cannot be interrupted (the core's optimizers have no cancel), and
  // a LocalizeOnce with a huge config may run for minutes: shutdown waits for the
  // pool only so long. Exiting then loses nothing acknowledged, as every stored map
  // is already durable (map_store.h) and the calls were cancelled.
  std::promise<void> stopped;
  std::future<void> stopped_future = stopped.get_future();
  std::thread stopper([&] {
    server.shutdown();
    stopped.set_value();
  });
  const double bound_s =
      std::max(0.0, options.shutdown_deadline_s) + std::max(0.0, shutdown_grace_s);
  if (stopped_future.wait_for(std::chrono::duration<double>(bound_s)) !=
      std::future_status::ready) {
    spdlog::warn(
        "psoloc-server: computations still running {} s after the signal; exiting without "
        "waiting for them",
        bound_s);
    spdlog::default_logger()->flush();
    std::_Exit(0);
  }
  stopper.join();
  spdlog::default_logger()->flush();
  return 0;
}
