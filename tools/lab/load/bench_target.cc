#include "tools/lab/load/bench_target.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <thread>

#include "remote/client_map.h"
#include "server/psoloc_server.h"
#include "wire/map_convert.h"

namespace psoloc {

Result<std::unique_ptr<BenchTarget>> BenchTarget::start_in_process(
    const InProcessServerParams& params, const Map& map) {
  std::unique_ptr<BenchTarget> target(new BenchTarget());
  if (params.quiet) {
    target->previous_log_level_ = static_cast<int>(spdlog::get_level());
    spdlog::set_level(spdlog::level::warn);
  }
  ServerOptions options;
  options.listen = "127.0.0.1:0";
  options.threads = params.threads;
  options.limits.max_sessions = params.max_sessions;
  target->server_ = std::make_unique<PsolocServer>();
  Result<int> port = target->server_->start(options);
  if (!port.ok()) return make_error("in-process server: " + port.error());
  target->address_ = target->server_->address();
  target->server_threads_ =
      params.threads > 0 ? params.threads
                         : static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
  client::ClientOptions client_options;
  client_options.address = target->address_;
  client::StatusOr<std::unique_ptr<client::Client>> client = client::Client::create(client_options);
  if (!client.ok())
    return make_error("client for " + target->address_ + ": " + client.status().to_string());
  target->client_ = std::move(*client);
  if (Status s = target->upload_map(map); !s.ok()) return make_error(s.error());
  return target;
}

Result<std::unique_ptr<BenchTarget>> BenchTarget::attach(std::unique_ptr<client::Client> client,
                                                         const Map& map) {
  if (client == nullptr) return make_error("attach: no client");
  std::unique_ptr<BenchTarget> target(new BenchTarget());
  target->address_ = client->options().address;
  target->client_ = std::move(client);
  if (Status s = target->upload_map(map); !s.ok()) return make_error(s.error());
  return target;
}

BenchTarget::~BenchTarget() {
  client_.reset();
  if (server_ != nullptr) server_->shutdown();
  server_.reset();
  if (previous_log_level_ >= 0) {
    spdlog::set_level(static_cast<spdlog::level::level_enum>(previous_log_level_));
  }
}

Status BenchTarget::upload_map(const Map& map) {
  client::StatusOr<client::PutMapResult> put = client_->put_map(to_client(map, map_name_));
  if (!put.ok()) {
    return make_error("put map '" + map_name_ + "' on " + address_ + ": " +
                      put.status().to_string());
  }
  return Status::Ok();
}

}  // namespace psoloc
