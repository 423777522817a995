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
#include "psoloc/client/session.h"
#include "psoloc/client/session_config.h"
#include "psoloc/client/status.h"
#include "psoloc/v1/map_service.pb.h"
#include "psoloc/v1/session_service.pb.h"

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
  StatusOr<v1::PutMapResponse> put_map(const v1::Map& map);
  StatusOr<v1::Map> get_map(const std::string& name);
  StatusOr<std::vector<v1::MapInfo>> list_maps();
  Status delete_map(const std::string& name);

  // SessionService, unary.
  StatusOr<v1::SessionInfo> create_session(const std::string& map_name,
                                           const SessionConfig& config = {});
  StatusOr<v1::SessionInfo> get_session(const std::string& id);
  StatusOr<std::vector<v1::SessionInfo>> list_sessions();
  StatusOr<v1::SessionInfo> close_session(const std::string& id);
  StatusOr<v1::LocalizeOnceResponse> localize_once(const v1::LocalizeOnceRequest& request);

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
