#pragma once

// RemoteLocalizer: the core Localizer interface on top of a server session (the
// Cartographer pattern: the client stub implements the in-process interface), so
// `psoloc localize --server` runs the same run_log() pipeline as offline.
//
// Lockstep: process() sends one scan and waits for the estimate with its sequence
// number before returning, so the server computes exactly the scans, odometry and
// order of an offline run; with the same config and seed the poses are equal.

#include <chrono>
#include <memory>
#include <string>

#include "core/common/result.h"
#include "core/localize/localizer.h"
#include "core/localize/localizer_config.h"
#include "psoloc/client/client.h"

namespace psoloc {

struct RemoteLocalizerOptions {
  // Longest wait for one estimate, reconnects included.
  std::chrono::milliseconds answer_timeout{120000};
  bool close_on_destroy = true;   // close the server session in the destructor
  client::BackoffPolicy backoff;  // stream reconnects
};

// A core scan as the SDK's plain type (same fields, same units).
client::Scan to_client(const Scan& scan);

class RemoteLocalizer : public Localizer {
 public:
  // Creates a session for `map_name` running `config` (remote/client_config.h) and
  // attaches its stream. The
  // client must outlive the localizer.
  static Result<std::unique_ptr<RemoteLocalizer>> create(
      client::Client& client, const std::string& map_name, const LocalizerConfig& config,
      const RemoteLocalizerOptions& options = {});
  ~RemoteLocalizer() override;

  // On a transport or server error this records error() and returns kLost without a
  // pose; every later call then returns at once. Callers check error() after a run.
  LocalizationResult process(const Scan& scan, const Pose2& odometry_delta) override;
  // Closes the server session and opens a fresh one with the same map and config.
  void reset() override;
  // Session::set_pose_hint: the server's localizer takes the hint before the next
  // scan (lockstep: nothing is in flight), so it is the offline one's.
  Status set_pose_hint(const Pose2& pose, const PoseCovariance& covariance) override;

  const std::string& session_id() const { return session_id_; }
  // OK until the first failure; then the one-line cause.
  const Status& error() const { return error_; }
  client::SessionStats stats() const;

 private:
  RemoteLocalizer(client::Client& client, std::string map_name, client::SessionConfig config,
                  RemoteLocalizerOptions options);
  Status open();
  void close();

  client::Client& client_;
  const std::string map_name_;
  const client::SessionConfig config_;
  const RemoteLocalizerOptions options_;
  std::unique_ptr<client::Session> session_;
  std::string session_id_;
  Status error_;
};

}  // namespace psoloc
