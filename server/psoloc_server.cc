#include "server/psoloc_server.h"

#include <algorithm>
#include <chrono>
#include <fstream>
#include <sstream>
#include <thread>

#include <grpcpp/ext/proto_server_reflection_plugin.h>
#include <grpcpp/health_check_service_interface.h>
#include <spdlog/spdlog.h>

#include "psoloc/build_info.h"

#include "core/common/host_port.h"
#include "core/io/pem_file.h"
#include "core/localize/make_localizer.h"
#include "server/bind_error.h"
#include "server/http/grpc_metrics_interceptor.h"
#include "server/http/http_server.h"
#include "server/http/server_metrics.h"
#include "server/http/session_feed.h"
#include "server/service/map_service.h"
#include "server/service/service_context.h"
#include "server/service/session_service.h"
#include "server/session/session_manager.h"
#include "server/storage/map_store.h"
#include "server/storage/prepared_map_cache.h"

namespace psoloc {

namespace {

Result<std::shared_ptr<grpc::ServerCredentials>> make_credentials(const ServerOptions& options) {
  const bool has_cert = !options.tls_cert_file.empty();
  const bool has_key = !options.tls_key_file.empty();
  if (!has_cert && !has_key) return grpc::InsecureServerCredentials();
  if (has_cert != has_key) return make_error("TLS needs both --tls-cert and --tls-key");
  Result<std::string> cert =
      read_pem_file(options.tls_cert_file, PemKind::kCertificate, "--tls-cert");
  if (!cert.ok()) return make_error(cert.error());
  Result<std::string> key = read_pem_file(options.tls_key_file, PemKind::kPrivateKey, "--tls-key");
  if (!key.ok()) return make_error(key.error());
  grpc::SslServerCredentialsOptions ssl;
  ssl.pem_key_cert_pairs.push_back({*key, *cert});
  return grpc::SslServerCredentials(ssl);
}

}  // namespace

PsolocServer::PsolocServer() = default;

PsolocServer::~PsolocServer() { shutdown(); }

Result<int> PsolocServer::start(const ServerOptions& options) {
  std::lock_guard<std::mutex> lock(lifecycle_mutex_);
  if (running_ || server_ != nullptr) return make_error("server already started");
  options_ = options;
  if (options_.limits.max_message_bytes <= 0) {
    return make_error("max message size must be > 0 bytes");
  }
  if (options_.limits.max_concurrent_localize_once == 0) {
    return make_error("max_concurrent_localize_once must be >= 1");
  }
  Result<HostPort> listen = parse_host_port(options_.listen, "--listen", kDefaultServerPort);
  if (!listen.ok()) return make_error(listen.error());
  Result<std::shared_ptr<grpc::ServerCredentials>> credentials = make_credentials(options_);
  if (!credentials.ok()) return make_error(credentials.error());

  Result<std::unique_ptr<MapStore>> store = MapStore::open(options_.data_dir);
  if (!store.ok()) return make_error(store.error());
  maps_ = std::move(store).value();
  prepared_maps_ = std::make_unique<PreparedMapCache>();

  const int threads = options_.threads > 0
                          ? options_.threads
                          : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  pool_ = std::make_unique<boost::asio::thread_pool>(static_cast<size_t>(threads));
  const bool with_http = !options_.http.listen.empty();
  if (with_http) {
    metrics_ = std::make_unique<ServerMetrics>(build_info::kVersion, build_info::kGitCommit);
    feed_ = std::make_shared<SessionFeed>(metrics_.get());
  }
  sessions_ = std::make_unique<SessionManager>(
      pool_->get_executor(),
      SessionManagerOptions{options_.limits.max_sessions, options_.idle_timeout_s, feed_});
  if (with_http) {
    Result<std::unique_ptr<HttpServer>> http = HttpServer::start(
        options_.http,
        HttpServerParts{*maps_, *sessions_, *feed_, *metrics_, [this] { return ready_.load(); },
                        options_.token, options_.tls_cert_file, options_.tls_key_file});
    if (!http.ok()) {
      sessions_->stop(grpc::Status(grpc::StatusCode::CANCELLED, "server failed to start"));
      pool_->join();
      return make_error(http.error());
    }
    http_ = std::move(http).value();
  }
  LocalizerFactory factory = options_.localizer_factory;
  if (!factory) {
    factory = [](std::shared_ptr<const PreparedMap> prepared, const LocalizerConfig& config) {
      return make_localizer(std::move(prepared), config);
    };
  }
  ctx_.reset(new ServiceContext{*maps_,
                                *prepared_maps_,
                                *sessions_,
                                streams_,
                                pool_->get_executor(),
                                options_.limits,
                                std::move(factory),
                                TokenAuth(options_.token),
                                {},
                                {0}});
  map_service_ = std::make_unique<MapServiceImpl>(*ctx_);
  session_service_ = std::make_unique<SessionServiceImpl>(*ctx_);

  // A port already taken is refused before gRPC tries it (and prints its own raw
  // error lines); the check after BuildAndStart still covers a race.
  if (listen->port != 0) {
    if (const std::string reason = bind_failure_reason(*listen); !reason.empty()) {
      http_.reset();  // stops it
      sessions_->stop(grpc::Status(grpc::StatusCode::CANCELLED, "server failed to start"));
      pool_->join();
      return make_error("--listen: cannot listen on " + listen->to_string() + ": " + reason);
    }
  }
  grpc::EnableDefaultHealthCheckService(true);
  grpc::reflection::InitProtoReflectionServerBuilderPlugin();
  grpc::ServerBuilder builder;
  int selected_port = 0;
  builder.AddListeningPort(listen->to_string(), *credentials, &selected_port);
  // gRPC sets SO_REUSEPORT by default: a second server on this port would then start
  // too, and the kernel would spread connections over both at random.
  builder.AddChannelArgument(GRPC_ARG_ALLOW_REUSEPORT, 0);
  builder.RegisterService(map_service_.get());
  builder.RegisterService(session_service_.get());
  builder.SetMaxReceiveMessageSize(options_.limits.max_message_bytes);
  builder.SetMaxSendMessageSize(options_.limits.max_message_bytes);
  // Detect dead robots (a stream that never ends) and allow client keepalive pings
  // every 10 s or slower.
  builder.AddChannelArgument(GRPC_ARG_KEEPALIVE_TIME_MS, 20'000);
  builder.AddChannelArgument(GRPC_ARG_KEEPALIVE_TIMEOUT_MS, 10'000);
  builder.AddChannelArgument(GRPC_ARG_HTTP2_MIN_RECV_PING_INTERVAL_WITHOUT_DATA_MS, 10'000);
  builder.AddChannelArgument(GRPC_ARG_KEEPALIVE_PERMIT_WITHOUT_CALLS, 1);
  if (metrics_ != nullptr) {
    std::vector<std::unique_ptr<grpc::experimental::ServerInterceptorFactoryInterface>> creators;
    creators.push_back(make_rpc_metrics_interceptor_factory(*metrics_));
    builder.experimental().SetInterceptorCreators(std::move(creators));
  }
  server_ = builder.BuildAndStart();
  if (server_ == nullptr || selected_port == 0) {
    server_.reset();
    http_.reset();  // stops it
    sessions_->stop(grpc::Status(grpc::StatusCode::CANCELLED, "server failed to start"));
    pool_->join();
    const std::string reason = bind_failure_reason(*listen);
    return make_error("--listen: cannot listen on " + listen->to_string() +
                      (reason.empty() ? std::string() : ": " + reason));
  }
  sessions_->start_expiry();
  port_ = selected_port;
  address_ = with_port(listen->to_string(), static_cast<uint16_t>(port_));
  running_ = true;
  ready_ = true;
  if (http_ != nullptr) {
    spdlog::info("psoloc-server: http on {}://{} (web view, /api/v1, /metrics)",
                 http_->tls() ? "https" : "http", http_->address());
  }
  spdlog::info(
      "psoloc-server: maps={} threads={} max_sessions={} max_concurrent_localize_once={} "
      "idle_timeout_s={} tls={} auth={}",
      maps_->size(), threads, options_.limits.max_sessions,
      options_.limits.max_concurrent_localize_once, options_.idle_timeout_s,
      !options_.tls_cert_file.empty(), ctx_->auth.enabled());
  return port_;
}

int PsolocServer::http_port() const { return http_ != nullptr ? http_->port() : 0; }

std::string PsolocServer::http_address() const {
  return http_ != nullptr ? http_->address() : std::string();
}

bool PsolocServer::on_worker_pool() const {
  return pool_ != nullptr && pool_->get_executor().running_in_this_thread();
}

void PsolocServer::shutdown() {
  std::lock_guard<std::mutex> lock(lifecycle_mutex_);
  if (!running_) return;
  running_ = false;
  ready_ = false;
  spdlog::info("psoloc-server: shutting down (deadline {} s)", options_.shutdown_deadline_s);
  if (auto* health = server_->GetHealthCheckService()) health->Shutdown();
  const grpc::Status stopping(grpc::StatusCode::CANCELLED, "the server is shutting down");
  streams_.finish_all(stopping);
  sessions_->stop(stopping);
  const auto deadline =
      std::chrono::system_clock::now() +
      std::chrono::duration_cast<std::chrono::system_clock::duration>(
          std::chrono::duration<double>(std::max(0.0, options_.shutdown_deadline_s)));
  server_->Shutdown(deadline);  // returns once every call has finished
  server_->Wait();
  pool_->join();  // computations of closed sessions end; nothing new is posted
  // The HTTP port last: its viewers saw their sessions close, and with the pool
  // joined no localization thread still holds one.
  if (http_ != nullptr) http_->stop();
  http_.reset();
  server_.reset();
  session_service_.reset();
  map_service_.reset();
  ctx_.reset();
  sessions_.reset();
  feed_.reset();
  metrics_.reset();
  prepared_maps_.reset();
  maps_.reset();
  pool_.reset();
  spdlog::info("psoloc-server: stopped");
}

}  // namespace psoloc
