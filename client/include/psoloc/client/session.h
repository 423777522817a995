#pragma once

// Session: one robot's localization stream (SessionService.Localize).
//
// Threading: each Session owns one manager thread that opens a synchronous gRPC
// bidi stream and writes queued scans, plus one reader thread per open stream that
// receives estimates. send() only queues, so it never blocks on the network. When
// the stream breaks the manager reconnects with exponential backoff and re-attaches
// by session id (the first message of every stream names the session). Scans that
// could not be written meanwhile are coalesced: their odometry deltas are composed
// (SE(2), robot frame) into the next scan, so no motion is lost. Scans that were
// written but not answered when a stream broke are re-sent with their original
// sequence numbers; the server ignores sequences it has already processed.
// Nothing busy-waits: threads sleep on condition variables. The destructor cancels
// the stream and joins both threads.

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "psoloc/client/backoff.h"
#include "psoloc/client/status.h"
#include "psoloc/client/types.h"

namespace psoloc::client {

enum class SessionState {
  kConnecting,    // the first stream is being opened
  kConnected,     // a stream is attached and the last write went through
  kReconnecting,  // the stream broke; waiting out the backoff or re-attaching
  kFailed,        // gave up (see Session::failure()); send() returns that status
  kClosed,        // close() was called
};

std::string_view to_string(SessionState state);

// Called on the session's reader thread for each estimate, before next_pose() can
// return it. Keep it short; it may call send() but must not destroy the Session.
using PoseCallback = std::function<void(const PoseEstimate&)>;
// Called on the session's manager thread on every state change, in order. `why` is
// the stream error behind kReconnecting / kFailed (OK otherwise).
using StateCallback = std::function<void(SessionState state, const Status& why)>;

struct SessionOptions {
  PoseCallback on_pose;    // may be empty
  StateCallback on_state;  // may be empty
  BackoffPolicy backoff;
  // Scans queued while connected before the oldest is coalesced into the next (its
  // odometry composed). While reconnecting only the newest scan is kept.
  size_t max_queued_scans = 16;
  // Estimates kept for next_pose(); the oldest is discarded beyond this.
  size_t max_queued_poses = 1024;
};

// The robot's map pose now, between estimates (Session::pose_at).
struct PoseNow {
  Pose2 pose;  // map frame
  // The scan whose verified (LOCALIZED) pose it extrapolates, and that scan's
  // timestamp (the clock of the scans' timestamp_s).
  uint64_t verified_sequence = 0;
  double verified_timestamp_s = 0.0;
  // Staleness: the newest sent scan's timestamp minus verified_timestamp_s. It grows
  // while estimates are not verified or do not arrive (a link outage): the pose is
  // then dead reckoning from an older fix, and its error grows with the odometry's.
  double age_s = 0.0;
};

struct SessionStats {
  uint64_t sent = 0;        // scans written to a stream (re-sends included)
  uint64_t answered = 0;    // estimates received
  uint64_t coalesced = 0;   // scans never sent: their odometry went with a later scan
  uint64_t resent = 0;      // unanswered scans re-sent after a reconnect
  uint64_t reconnects = 0;  // streams opened after the first
};

class Session {
 public:
  class Impl;
  explicit Session(std::shared_ptr<Impl> impl);
  ~Session();  // close()
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  const std::string& id() const;

  // Queues a scan with the robot's motion since the previous send() (identity for
  // the first). Returns the sequence number its estimate will carry, or an error:
  // INVALID_ARGUMENT for a scan or odometry the server would refuse (the server's
  // own rules; the message names the field, e.g. "scan.lasers[0].ranges[3] is -1, must
  // be >= 0 (...)"), the failure status once kFailed, FAILED_PRECONDITION after
  // close(). A refused scan's valid odometry is kept: the next scan carries it. A scan
  // the server still refuses (its size limits) comes back as a kRejected estimate
  // naming the reason; the session goes on. Never blocks on the network.
  StatusOr<uint64_t> send(const Scan& scan, const OdometryDelta& odometry);

  // The oldest estimate not yet taken, waiting up to `timeout`. DEADLINE_EXCEEDED
  // on timeout; the failure status when the session failed and none is left.
  StatusOr<PoseEstimate> next_pose(std::chrono::milliseconds timeout);

  // Waits until every queued scan has been answered (or coalesced away by the
  // server). DEADLINE_EXCEEDED on timeout.
  Status drain(std::chrono::milliseconds timeout);

  // The robot's map pose at control rate (a 50 Hz controller between 6 Hz
  // estimates): the last verified pose composed with the odometry of every scan
  // sent since its scan, and with `since_last_send`, the motion since the last
  // send() (robot frame, as send() takes it). That is the map->odom correction of
  // the last verified pose applied to the latest odometry. Unverified, lost and
  // ambiguous estimates leave the correction as it was (age_s grows). Empty until
  // a pose has been verified. Thread-safe, never blocks on the network.
  std::optional<PoseNow> pose_at(const OdometryDelta& since_last_send = {}) const;

  // A pose hint (AMCL's /initialpose; the ROS node's `initialpose`): the robot is
  // about at `pose` (map frame) with this covariance of (x, y, theta), row-major,
  // m^2, m*rad, rad^2, e.g. {0.25, 0, 0, 0, 0.25, 0, 0, 0, 0.0685} (RViz's 0.5 m,
  // 15 deg). The server forgets the pose and searches around the hint next to its
  // whole-map search: the hint is reported kLocalized only once the scans confirm
  // a place in its region, and a wrong hint gives no fix (the whole-map search goes
  // on). pose_at() is empty again until then. One unary call, waiting up to the
  // client's call deadline: INVALID_ARGUMENT naming the field for a bad hint (a
  // covariance that is not positive definite, a pose off the map), or for a session
  // whose localizer takes no hints (optimizer mcl, the paper preset).
  Status set_pose_hint(const Pose2& pose, const PoseCovariance& covariance);
  // Forgets the pose and searches the whole map again (AMCL's global_localization):
  // the kidnapped robot an operator knows about. pose_at() is empty again until the
  // next verified pose.
  Status relocalize();

  SessionState state() const;
  // Why the session is kFailed (OK otherwise).
  Status failure() const;
  SessionStats stats() const;

  // Ends the stream and stops the threads; the server-side session stays open
  // (Client::close_session ends it). With every scan answered (after drain()) the
  // stream is half-closed and the server ends it with OK; otherwise, or when that
  // takes longer than a second, it is cancelled. Idempotent.
  void close();

  // Test hook: cancels the current stream as a network fault would; the session
  // then reconnects.
  void break_stream_for_testing();

 private:
  std::shared_ptr<Impl> impl_;
};

}  // namespace psoloc::client
