#pragma once

// Session::Impl: the queues and the two threads behind a Session. Internal.
// Locking: every member below mu_ is guarded by it; callbacks run without it.

#include <grpcpp/grpcpp.h>

#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "client/src/connection.h"
#include "psoloc/client/map_odom_correction.h"
#include "psoloc/client/session.h"
#include "psoloc/v1/session_service.grpc.pb.h"

namespace psoloc::client {

class Session::Impl {
 public:
  Impl(std::shared_ptr<const Connection> connection, std::string id, SessionOptions options);
  ~Impl();
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  void start();  // starts the manager thread
  const std::string& id() const { return id_; }
  StatusOr<uint64_t> send(const Scan& scan, const OdometryDelta& odometry);
  StatusOr<PoseEstimate> next_pose(std::chrono::milliseconds timeout);
  Status drain(std::chrono::milliseconds timeout);
  std::optional<PoseNow> pose_at(const OdometryDelta& since_last_send) const;
  Status set_pose_hint(const Pose2& pose, const PoseCovariance& covariance);
  Status relocalize();
  SessionState state() const;
  Status failure() const;
  SessionStats stats() const;
  void close();
  void break_stream();

 private:
  using Stream = grpc::ClientReaderWriter<v1::LocalizeRequest, v1::PoseEstimate>;
  struct Outbound {
    uint64_t sequence = 0;
    double timestamp_s = 0.0;
    v1::Scan scan;
    OdometryDelta odometry;  // since the previous scan queued on this session
  };
  struct StateChange {
    SessionState state;
    Status why;
  };

  void run();  // manager thread: connect, write, back off
  // Before every stream: checks the session exists, learns the server's scan count
  // (first time) and drops from resend_ what the server already received.
  Status prepare_locked(std::unique_lock<std::mutex>& lock);
  // One stream from open to Finish(); returns its final status.
  Status stream_once(std::unique_lock<std::mutex>& lock, std::vector<StateChange>* changes);
  StatusOr<uint64_t> fetch_received_scans();  // GetSession counters.scans
  void read_loop(Stream* stream);             // reader thread of one stream
  // The backoff between reconnect attempts: up to `delay`, over as soon as the
  // channel is READY (a server that is back) or close() is called. Without mu_.
  void wait_for_server(std::chrono::milliseconds delay);
  void coalesce_oldest_locked();
  // After a hint or relocalization the server accepted: no pose_at() until the
  // next verified pose of a later scan.
  void forget_pose();
  void set_state_locked(SessionState state, const Status& why, std::vector<StateChange>* changes);
  void notify(std::vector<StateChange>* changes);  // without mu_

  const std::shared_ptr<const Connection> connection_;
  const std::unique_ptr<v1::SessionService::Stub> stub_;
  const std::string id_;
  SessionOptions options_;

  mutable std::mutex mu_;
  std::condition_variable cv_;       // manager: work, stream end, close
  std::condition_variable pose_cv_;  // next_pose() / drain() waiters
  std::deque<Outbound> pending_;     // never written
  std::deque<Outbound> resend_;      // written on a broken stream, unanswered
  std::deque<Outbound> in_flight_;   // written on the current stream, unanswered
  std::deque<PoseEstimate> poses_;
  SessionState state_ = SessionState::kConnecting;
  Status failure_;
  SessionStats stats_;
  uint64_t next_sequence_ = 1;
  // pose_at(): the odometry of the sent scans composed from the first (the SDK's
  // own odom frame) and the map->odom correction of the last verified one.
  Pose2 odometry_pose_;
  OdometryDelta unsent_odometry_;  // motion of refused send()s, carried by the next scan
  double last_timestamp_s_ = 0.0;
  MapOdomCorrection correction_;
  bool closing_ = false;
  bool stopped_ = false;  // the manager thread has finished
  bool stream_ended_ = false;
  bool answered_on_stream_ = false;
  bool need_baseline_ = true;       // expected_received_ not yet read from the server
  uint64_t expected_received_ = 0;  // server's counters.scans if every write arrived
  uint64_t opened_streams_ = 0;
  grpc::ClientContext* active_context_ = nullptr;
  std::thread manager_;
};

}  // namespace psoloc::client
