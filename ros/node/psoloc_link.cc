// The node's only use of the SDK's Client/Session API. Map and config files go to
// the server as they are (Client::put_map_file, SessionConfig::yaml): the server
// reads them with the CLI's readers, so the node applies no rules of its own.
#include "ros/node/psoloc_link.h"

#include <fstream>
#include <mutex>
#include <utility>

#include "psoloc/client/client.h"
#include "tools/psoloc/run/command_error.h"
#include "tools/psoloc/run/server_options.h"
#include "wire/map_convert.h"

namespace psoloc::ros_node {

namespace {

client::Status invalid(const std::string& message) {
  return client::make_status(client::StatusCode::kInvalidArgument, message);
}

// The CLI's messages name its flags; a ROS user set the node's parameters.
std::string with_param_names(std::string message) {
  static const std::pair<const char*, const char*> kNames[] = {
      {"--token-file", "~token_file"}, {"--tls-ca", "~tls_ca"}, {"--server", "~server"},
      {"--config", "~config_file"},    {"--preset", "~preset"}, {"--seed", "~seed"}};
  for (const auto& [flag, param] : kNames) {
    const std::string from(flag);
    for (size_t at = message.find(from); at != std::string::npos; at = message.find(from, at + 1)) {
      message.replace(at, from.size(), param);
    }
  }
  return message;
}

}  // namespace

class PsolocLink::Impl {
 public:
  LinkSettings settings;
  LinkCallbacks callbacks;
  std::unique_ptr<client::Client> client;
  client::SessionConfig config;

  mutable std::mutex mutex;  // guards session
  std::unique_ptr<client::Session> session;
};

client::StatusOr<std::unique_ptr<PsolocLink>> PsolocLink::create(const LinkSettings& settings,
                                                                 LinkCallbacks callbacks) {
  auto impl = std::make_unique<Impl>();
  impl->settings = settings;
  impl->callbacks = std::move(callbacks);
  if (settings.map_name.empty()) return invalid("~map_name is empty: name the map on the server");
  try {
    // The CLI's rules for the same settings (its flag names appear in its messages).
    ConnectionOptions connection;
    connection.address = settings.server;
    connection.token_file = settings.token_file;
    connection.tls_ca = settings.tls_ca;
    impl->client = connect_client(connection);
  } catch (const CommandError& error) {
    return invalid(with_param_names(error.what()));
  }
  // The server checks the preset and the file's keys; here only what it cannot see.
  impl->config = client::SessionConfig(settings.preset);
  if (!settings.config_file.empty()) {
    client::StatusOr<client::SessionConfig> config =
        client::SessionConfig::from_yaml_file(settings.config_file, settings.preset);
    if (!config.ok()) return invalid("~config_file: " + config.status().message);
    impl->config = std::move(*config);
  }
  if (settings.seed) impl->config.seed(*settings.seed);
  if (!settings.map_file.empty() && !std::ifstream(settings.map_file)) {
    return invalid("~map_file: " + settings.map_file + ": cannot open (expected a map YAML)");
  }
  return std::unique_ptr<PsolocLink>(new PsolocLink(std::move(impl)));
}

PsolocLink::PsolocLink(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

PsolocLink::~PsolocLink() { close_session(); }

client::Status PsolocLink::start_session() {
  close_session();
  if (!impl_->settings.map_file.empty()) {
    client::StatusOr<client::PutMapResult> put =
        impl_->client->put_map_file(impl_->settings.map_name, impl_->settings.map_file);
    if (!put.ok()) return put.status();
  }
  client::SessionOptions options;
  options.on_pose = impl_->callbacks.on_estimate;
  if (impl_->callbacks.on_state) {
    options.on_state = [on_state = impl_->callbacks.on_state](client::SessionState state,
                                                              const client::Status& why) {
      on_state(state, why.ok() ? std::string() : why.to_string());
    };
  }
  client::StatusOr<std::unique_ptr<client::Session>> session =
      impl_->client->start_session(impl_->settings.map_name, impl_->config, std::move(options));
  if (!session.ok()) return session.status();
  std::lock_guard<std::mutex> lock(impl_->mutex);
  impl_->session = std::move(*session);
  return client::Status::Ok();
}

client::StatusOr<uint64_t> PsolocLink::send(const client::Scan& scan,
                                            const client::OdometryDelta& delta) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  if (!impl_->session) {
    return client::make_status(client::StatusCode::kFailedPrecondition,
                               "no psoloc session is open");
  }
  return impl_->session->send(scan, delta);
}

namespace {

// The session's id when its stream is connected. A call runs on a ROS callback
// thread: with the server away it would block that thread for the call deadline.
client::StatusOr<std::string> connected_session(const std::string& id,
                                                std::optional<client::SessionState> state) {
  if (id.empty() || !state) {
    return client::make_status(client::StatusCode::kFailedPrecondition,
                               "no psoloc session is open");
  }
  if (*state != client::SessionState::kConnected) {
    return client::make_status(client::StatusCode::kFailedPrecondition,
                               "the session is " + std::string(client::to_string(*state)) +
                                   ", not connected to the server; send it again later");
  }
  return id;
}

}  // namespace

client::Status PsolocLink::set_pose_hint(const client::Pose2& pose,
                                         const client::PoseCovariance& covariance) {
  client::StatusOr<std::string> id = connected_session(session_id(), session_state());
  if (!id.ok()) return id.status();
  return impl_->client->set_pose_hint(*id, pose, covariance);
}

client::Status PsolocLink::relocalize() {
  client::StatusOr<std::string> id = connected_session(session_id(), session_state());
  if (!id.ok()) return id.status();
  return impl_->client->relocalize(*id);
}

std::optional<client::SessionState> PsolocLink::session_state() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  if (!impl_->session) return std::nullopt;
  return impl_->session->state();
}

std::string PsolocLink::session_id() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->session ? impl_->session->id() : std::string();
}

std::string PsolocLink::server() const { return impl_->client->options().address; }

void PsolocLink::close_session() {
  std::unique_ptr<client::Session> session;
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    session = std::move(impl_->session);
  }
  if (!session) return;
  const std::string id = session->id();
  const bool reachable = session->state() == client::SessionState::kConnected;
  session->close();  // joins the SDK threads: never under the lock their callbacks take
  // Best effort, and only while the server answers: a node stopping while its server is
  // down must not wait out the call deadline (the server expires idle sessions).
  if (reachable) (void)impl_->client->close_session(id);
}

}  // namespace psoloc::ros_node
