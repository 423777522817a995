#pragma once

// Client: a connection to a psoloc server. Unary calls (maps, sessions) take the
// per-call deadline from ClientOptions; streaming goes through Session objects.
// Thread-safe; Sessions may outlive their Client.

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "psoloc/client/backoff.h"
#include "psoloc/client/maps.h"
#include "psoloc/client/session.h"
#include "psoloc/client/session_config.h"
#include "psoloc/client/session_info.h"
#include "psoloc/client/status.h"
#include "psoloc/client/types.h"

namespace psoloc::client {

struct ClientOptions {
  std::string address = "127.0.0.1:50051";  // host:port
  // PEM root certificates: when set, the channel uses TLS with these roots (an
  // empty string means the system roots). Unset: plaintext.
  std::optional<std::string> tls_root_cert_pem;
  // Sent as "authorization: Bearer <token>" on every call when non-empty.
  std::string bearer_token;
  std::chrono::milliseconds call_deadline{10000};  // per unary call
  // Bounds the channel's own reconnect backoff too, so a restarted server is
  // found again within these delays.
  BackoffPolicy reconnect;
};

class Client {
 public:
  // INVALID_ARGUMENT for an empty address, a non-positive deadline or a bad backoff.
  // Does not connect yet: the first call does.
  static StatusOr<std::unique_ptr<Client>> create(const ClientOptions& options);
  ~Client();
  Client(const Client&) = delete;
  Client& operator=(const Client&) = delete;

  const ClientOptions& options() const;

  // MapService.
  // Uploads a map file as `name`: a wall-map YAML or a ROS map_server YAML with its
  // image (PGM or PNG; a relative `image:` is taken from the YAML's folder). The
  // server parses the files with the reader of `psoloc map put` (one parser, one set
  // of rules); errors name the file and what was expected, e.g. INVALID_ARGUMENT
  // "map.yaml: resolution: expected a number > 0, got '-1'", NOT_FOUND "map.yaml:
  // cannot open" for a file the SDK cannot read.
  StatusOr<PutMapResult> put_map_file(const std::string& name, const std::string& path);
  // Uploads a map built in memory.
  StatusOr<PutMapResult> put_map(const Map& map);
  StatusOr<Map> get_map(const std::string& name);
  StatusOr<std::vector<MapInfo>> list_maps();
  Status delete_map(const std::string& name);

  // SessionService, unary.
  StatusOr<SessionInfo> create_session(const std::string& map_name,
                                       const SessionConfig& config = {});
  StatusOr<SessionInfo> get_session(const std::string& id);
  StatusOr<std::vector<SessionInfo>> list_sessions();
  StatusOr<SessionInfo> close_session(const std::string& id);
  // Session::set_pose_hint / Session::relocalize by session id.
  Status set_pose_hint(const std::string& id, const Pose2& pose, const PoseCovariance& covariance);
  Status relocalize(const std::string& id);
  // Two scans and the motion between them (in the robot frame at `first`): both
  // verified poses of an Algorithm 4 pair, no session needed.
  StatusOr<LocalizeOnceResult> localize_once(const std::string& map_name,
                                             const SessionConfig& config, const Scan& first,
                                             const Scan& second, const OdometryDelta& odometry);

  // Opens the Localize stream of an existing session. The stream is opened in the
  // background; connection problems show in Session::state(), not here.
  StatusOr<std::unique_ptr<Session>> attach_session(const std::string& id,
                                                    SessionOptions options = {});
  // create_session + attach_session.
  StatusOr<std::unique_ptr<Session>> start_session(const std::string& map_name,
                                                   const SessionConfig& config,
                                                   SessionOptions options = {});

 private:
  class Impl;
  explicit Client(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace psoloc::client
