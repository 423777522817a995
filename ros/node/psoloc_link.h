#pragma once

// PsolocLink: everything the node asks of psoloc-server, in one place, so the node
// depends on the SDK through this small interface only (plain SDK types in, plain
// SDK types out). Connection settings follow the `psoloc` CLI (its connect_client);
// the map file and the config file go to the server as they are, which reads them
// with the CLI's readers: the node's preset + config_file + seed give the session
// `psoloc localize --preset P --config F --seed S` would run.

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "psoloc/client/session.h"
#include "psoloc/client/status.h"
#include "psoloc/client/types.h"

namespace psoloc::ros_node {

struct LinkSettings {
  std::string server;       // host:port
  std::string token_file;   // bearer token, first line; empty = none
  std::string tls_ca;       // PEM roots; empty = plaintext
  std::string map_name;     // the map on the server (with map_file: the name to upload as)
  std::string map_file;     // a map YAML to upload first; empty = map_name must exist
  std::string preset;       // "default", "paper", "building"
  std::string config_file;  // localizer YAML over the preset; empty = none
  std::optional<uint64_t> seed;
};

struct LinkCallbacks {
  std::function<void(const client::PoseEstimate&)> on_estimate;  // SDK reader thread
  std::function<void(client::SessionState, const std::string& why)> on_state;
};

class PsolocLink {
 public:
  // Reads the token/CA/map/config files and connects (lazily, as the SDK does).
  // INVALID_ARGUMENT naming the parameter for an unreadable file or a bad value.
  static client::StatusOr<std::unique_ptr<PsolocLink>> create(const LinkSettings& settings,
                                                              LinkCallbacks callbacks);
  ~PsolocLink();
  PsolocLink(const PsolocLink&) = delete;
  PsolocLink& operator=(const PsolocLink&) = delete;

  // Uploads map_file (when set) and opens a new session: a global search with no
  // memory of earlier ones. Closes the previous session first.
  client::Status start_session();
  // Session::send(); FAILED_PRECONDITION when no session is open.
  client::StatusOr<uint64_t> send(const client::Scan& scan, const client::OdometryDelta& delta);
  // kFailed included: the SDK gave up (e.g. a restarted server forgot the session).
  // Session::set_pose_hint / relocalize of the open session (the server verifies a
  // hint); FAILED_PRECONDITION at once when none is open or its stream is not
  // connected (never a wait for an absent server). One unary call each.
  client::Status set_pose_hint(const client::Pose2& pose, const client::PoseCovariance& covariance);
  client::Status relocalize();
  std::optional<client::SessionState> session_state() const;
  std::string session_id() const;
  std::string server() const;
  // Ends the server-side session and stops the stream.
  void close_session();

 private:
  class Impl;
  explicit PsolocLink(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace psoloc::ros_node
